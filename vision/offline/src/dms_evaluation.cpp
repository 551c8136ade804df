#include "naokick/vision_offline/dms_evaluation.hpp"

#include <algorithm>
#include <cmath>

namespace naokick::vision {

namespace {

double percentile95(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  // Nearest rank: the smallest value with at least 95 % of the values at or below it.
  const auto rank = static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(v.size())));
  return v[std::max<std::size_t>(rank, 1) - 1];
}

AxisErrorStats axisStats(const std::vector<Eigen::Vector2d>& e, int axis) {
  AxisErrorStats s;
  if (e.empty()) return s;
  std::vector<double> abs;
  abs.reserve(e.size());
  double sum = 0.0;
  for (const auto& v : e) {
    sum += v(axis);
    abs.push_back(std::abs(v(axis)));
  }
  s.mean = sum / static_cast<double>(e.size());
  double var = 0.0;
  for (const auto& v : e) var += (v(axis) - s.mean) * (v(axis) - s.mean);
  s.std = std::sqrt(var / static_cast<double>(e.size()));
  s.maxAbs = *std::max_element(abs.begin(), abs.end());
  s.p95Abs = percentile95(std::move(abs));
  return s;
}

}  // namespace

ErrorStats errorStats(const std::vector<Eigen::Vector2d>& errors, int missing) {
  ErrorStats s;
  s.count = static_cast<int>(errors.size());
  s.missing = missing;
  s.x = axisStats(errors, 0);
  s.y = axisStats(errors, 1);
  std::vector<double> d;
  d.reserve(errors.size());
  for (const auto& e : errors) d.push_back(e.norm());
  double sum = 0.0;
  for (double v : d) sum += v;
  s.meanDistance = d.empty() ? 0.0 : sum / static_cast<double>(d.size());
  s.p95Distance = percentile95(std::move(d));
  return s;
}

GroundEstimator networkEstimator(const dms::Mlp& net, const DmsTask& task) {
  return [&net, task](const DmsSample& s) -> std::optional<Eigen::Vector2d> {
    const Eigen::Vector2d g = net.infer(dmsInput(task, s.pixel, s.headYawRad, s.headPitchRad));
    if (!g.allFinite()) return std::nullopt;
    return g;
  };
}

GroundEstimator pinholeEstimator(const DmsGeometry& geometry, const DmsTask& task) {
  return [&geometry, task](const DmsSample& s) -> std::optional<Eigen::Vector2d> {
    const auto g = pixelToGroundPinhole(geometry.view(task.camera, s.headYawRad, s.headPitchRad),
                                        s.pixel, task.pointHeightM);
    if (!g) return std::nullopt;
    return g->head<2>();
  };
}

GroundEstimator calibratedPinholeEstimator(const DmsGeometry& geometry, const DmsTask& task,
                                           const CameraCalibration& calibration) {
  return [&geometry, task, calibration](const DmsSample& s) -> std::optional<Eigen::Vector2d> {
    CameraView view = geometry.view(task.camera, s.headYawRad, s.headPitchRad);
    view.calibration = calibration;
    const auto g = pixelToGroundUndistorted(view, s.pixel, task.pointHeightM);
    if (!g) return std::nullopt;
    return g->head<2>();
  };
}

GroundRegion kickReachRegion() { return {"kick reach", 0.10, 0.25, 0.12}; }

EstimatorRun runEstimator(const GroundEstimator& estimator, const std::vector<DmsSample>& samples) {
  EstimatorRun run;
  run.estimates.reserve(samples.size());
  for (const DmsSample& s : samples) run.estimates.push_back(estimator(s));
  return run;
}

ErrorStats evaluate(const EstimatorRun& run, const std::vector<DmsSample>& samples,
                    const GroundRegion* region) {
  std::vector<Eigen::Vector2d> errors;
  int missing = 0;
  for (std::size_t i = 0; i < samples.size() && i < run.estimates.size(); ++i) {
    if (region != nullptr && !region->contains(samples[i].groundR)) continue;
    if (!run.estimates[i]) {
      ++missing;
      continue;
    }
    errors.push_back(*run.estimates[i] - samples[i].groundR);
  }
  return errorStats(errors, missing);
}

}  // namespace naokick::vision

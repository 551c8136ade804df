#pragma once
// Errors of a ground-point estimator on DMS samples, per axis as the paper reports them (mean
// and standard deviation of estimate − truth) plus the 95th percentile of |error|, and the
// estimators compared: the network, the pinhole through the kinematic chain (what SPL teams
// use, no distortion model) and the pinhole corrected with a calibrateCamera distortion.
// Not real-time safe.

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "naokick/dms/mlp.hpp"
#include "naokick/vision_offline/dms_dataset.hpp"

namespace naokick::vision {

struct AxisErrorStats {
  double mean = 0.0;    // of estimate − truth, m
  double std = 0.0;     // population standard deviation of estimate − truth, m
  double p95Abs = 0.0;  // 95th percentile of |estimate − truth|, m
  double maxAbs = 0.0;
};

struct ErrorStats {
  int count = 0;    // samples with an estimate
  int missing = 0;  // samples the estimator gave no answer for (ray above the horizon)
  AxisErrorStats x;
  AxisErrorStats y;
  double meanDistance = 0.0;  // mean ‖error‖, m
  double p95Distance = 0.0;
};

/// Statistics of the errors (estimate − truth); `missing` is copied through.
ErrorStats errorStats(const std::vector<Eigen::Vector2d>& errors, int missing = 0);

/// A ground-point estimate for one sample; nullopt = no answer.
using GroundEstimator = std::function<std::optional<Eigen::Vector2d>(const DmsSample&)>;

/// The paper's network: Mlp::infer on dmsInput(task, sample.pixel, head).
GroundEstimator networkEstimator(const dms::Mlp& net, const DmsTask& task);
/// The pinhole without distortion through the kinematic chain at the sample's head pose.
GroundEstimator pinholeEstimator(const DmsGeometry& geometry, const DmsTask& task);
/// The pinhole after undistorting with `calibration` (e.g. calibrateCamera's estimate).
GroundEstimator calibratedPinholeEstimator(const DmsGeometry& geometry, const DmsTask& task,
                                           const CameraCalibration& calibration);

/// A sub-region of the ground, e.g. the kick's reach.
struct GroundRegion {
  std::string name;
  double xMinM = -1e9;
  double xMaxM = 1e9;
  double yAbsMaxM = 1e9;
  bool contains(const Eigen::Vector2d& g) const {
    return g.x() >= xMinM && g.x() <= xMaxM && std::abs(g.y()) <= yAbsMaxM;
  }
};

/// The kick's reach: 0.10–0.25 m ahead, |y| ≤ 0.12 m (issue 5; the ball positions the planner
/// can kick from without walking).
GroundRegion kickReachRegion();

struct EstimatorRun {
  std::vector<std::optional<Eigen::Vector2d>> estimates;  // per sample
};

EstimatorRun runEstimator(const GroundEstimator& estimator, const std::vector<DmsSample>& samples);
/// The errors of `run` over the samples inside `region` (all if nullptr).
ErrorStats evaluate(const EstimatorRun& run, const std::vector<DmsSample>& samples,
                    const GroundRegion* region = nullptr);

}  // namespace naokick::vision

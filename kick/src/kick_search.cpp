// The online choice of what the paper leaves free (kick-feasibility.md): a coordinate search
// over the kick's shape that maximises its smallest margin, then a check at every tick.

#include <fmt/format.h>

#include <array>
#include <functional>
#include <vector>

#include "naokick/kick/whole_body_kick.hpp"

namespace naokick::kick {
namespace {

/// One free parameter and the values the search tries for it.
struct Axis {
  std::function<double&(KickShape&)> field;
  std::vector<double> values;
};

std::vector<Axis> searchAxes() {
  return {
      {[](KickShape& s) -> double& { return s.comInwardM; }, {0.0, 0.01, 0.02, 0.03}},
      {[](KickShape& s) -> double& { return s.torsoLeanRad; }, {0.0, 0.05, 0.1, 0.15, 0.2}},
      {[](KickShape& s) -> double& { return s.swingRollRad; }, {-0.2, -0.1, 0.0, 0.1, 0.2, 0.3}},
      {[](KickShape& s) -> double& { return s.comForwardM; }, {-0.02, -0.01, 0.0, 0.01, 0.02}},
      {[](KickShape& s) -> double& { return s.hipDropM; }, {0.0, 0.01, 0.02}},
      {[](KickShape& s) -> double& { return s.swingPitchRad; }, {-0.1, 0.0, 0.1}},
      {[](KickShape& s) -> double& { return s.startOffsetAlongKUpM.y(); }, {0.0, 0.01, 0.02, 0.03, 0.04}},
      {[](KickShape& s) -> double& { return s.startOffsetAlongKUpM.x(); }, {-0.03, -0.04, -0.05, -0.06}},
      {[](KickShape& s) -> double& { return s.endOffsetAlongKUpM.x(); }, {0.02, 0.03, 0.04}},
      {[](KickShape& s) -> double& { return s.endOffsetAlongKUpM.y(); }, {0.005, 0.01, 0.02}},
      {[](KickShape& s) -> double& { return s.torsoPitchRad; }, {0.0, 0.05, 0.1}},
  };
}

constexpr std::size_t kSearchStride = 3;  // every third tick while ranking shapes
constexpr int kRounds = 2;

KickRequest shifted(const KickRequest& r, const Eigen::Vector2d& stepM) {
  KickRequest out = r;
  out.ballInRobotM.head<2>() -= stepM;
  out.targetInRobotM.head<2>() -= stepM;
  return out;
}

}  // namespace

KickPlanResult planKick(const motion::MotionConfig& motion, const KickConfig& config, const KickRequest& request) {
  KickShape best = defaultShape(config);
  double bestScore = evaluateKick(motion, config, request, best, kSearchStride).kick.diagnostics.score;
  const std::vector<Axis> axes = searchAxes();
  for (int round = 0; round < kRounds; ++round) {
    for (const Axis& axis : axes) {
      KickShape trial = best;
      for (double v : axis.values) {
        axis.field(trial) = v;
        const double score = evaluateKick(motion, config, request, trial, kSearchStride).kick.diagnostics.score;
        if (score > bestScore) {
          bestScore = score;
          best = trial;
        }
      }
    }
  }
  KickPlanResult result = evaluateKick(motion, config, request, best, 1);
  if (result.ok() || result.reason == KickRefusal::Geometry) return result;

  // Refused: where would the robot have to stand? Try steps of 2 cm up to 6 cm, nearest first.
  std::vector<Eigen::Vector2d> steps;
  for (int ix = -3; ix <= 3; ++ix) {
    for (int iy = -3; iy <= 3; ++iy) {
      if (ix != 0 || iy != 0) steps.emplace_back(0.02 * ix, 0.02 * iy);
    }
  }
  std::sort(steps.begin(), steps.end(), [](const auto& a, const auto& b) { return a.norm() < b.norm(); });
  for (const Eigen::Vector2d& step : steps) {
    if (evaluateKick(motion, config, shifted(request, step), best, kSearchStride).kick.diagnostics.score >= 0.0) {
      result.suggestedOffsetM = step;
      result.offsetFound = true;
      result.message += fmt::format("; stepping by ({:+.2f}, {:+.2f}) m would let it fit", step.x(), step.y());
      break;
    }
  }
  if (!result.offsetFound) result.message += "; no step within 6 cm makes it fit";
  return result;
}

}  // namespace naokick::kick

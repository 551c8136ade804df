#include "naokick/kick/servo_lead.hpp"

#include <algorithm>

#include "naokick/lola/cycle.hpp"

namespace naokick::kick {

namespace {

/// A cut step stays this far under the limit: the tick sends float angles, and a step exactly at
/// the limit rounds over it as often as not (the safety filter would then cut it again).
constexpr double kFloatMarginRad = 1e-5;

/// Pose i led by leadS: each joint ahead by leadS × its speed there, inside its limits.
model::JointAngles ledPose(const std::vector<model::JointAngles>& q, std::size_t i,
                           const model::JointLimits& limits, double leadS) {
  const std::size_t before = i == 0 ? 0 : i - 1;
  const std::size_t after = std::min(i + 1, q.size() - 1);
  const double spanS = static_cast<double>(after - before) * lola::kCycleS;
  model::JointAngles out = q[i];
  for (std::size_t j = 0; j < lola::kJointCount; ++j) {
    const double led = q[i][j] + leadS * (q[after][j] - q[before][j]) / spanS;
    out[j] = std::clamp(led, limits[j].minRad, limits[j].maxRad);
  }
  return out;
}

}  // namespace

LedPoses leadForServos(const std::vector<model::JointAngles>& planned,
                       const model::JointLimits& limits, double speedFraction, double leadS) {
  LedPoses out;
  out.commands = planned;
  if (leadS <= 0.0 || planned.size() < 3) return out;
  for (std::size_t i = 1; i + 1 < planned.size(); ++i) {
    const model::JointAngles wanted = ledPose(planned, i, limits, leadS);
    const model::JointAngles& previous = out.commands[i - 1];
    bool cut = false;
    for (std::size_t j = 0; j < lola::kJointCount; ++j) {
      const double step = limits[j].maxStepRad(speedFraction) - kFloatMarginRad;
      const double q = std::clamp(wanted[j], previous[j] - step, previous[j] + step);
      cut = cut || q != wanted[j];
      out.commands[i][j] = q;
    }
    if (cut) ++out.speedCutTicks;
  }
  return out;
}

}  // namespace naokick::kick

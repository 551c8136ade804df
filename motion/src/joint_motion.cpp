#include "naokick/motion/joint_motion.hpp"

#include <algorithm>
#include <cmath>

namespace naokick::motion {

double minimumJerk(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * s * (10.0 + s * (-15.0 + 6.0 * s));
}

void JointMotion::start(const JointAngles& from, const JointAngles& to, double minDurationS,
                        const JointStiffness& stiffnessFrom, const JointStiffness& stiffnessTo,
                        double stiffnessRampS, const config::JointLimits& limits,
                        double speedFraction) {
  from_ = from;
  to_ = to;
  stiffnessFrom_ = stiffnessFrom;
  stiffnessTo_ = stiffnessTo;
  durationS_ = minDurationS;
  for (std::size_t i = 0; i < lola::kJointCount; ++i) {
    const double allowed = limits[i].speedRadPerS * speedFraction;
    durationS_ = std::max(durationS_, kMinimumJerkPeakSlope * std::abs(to[i] - from[i]) / allowed);
  }
  // Whole cycles, so that the last step lands exactly on the target.
  durationS_ = std::max(kCycleS, std::ceil(durationS_ / kCycleS) * kCycleS);
  rampS_ = stiffnessRampS;
  timeS_ = 0.0;
}

void JointMotion::step(JointAngles& position, JointStiffness& stiffness) {
  timeS_ += kCycleS;
  const double b = minimumJerk(timeS_ / durationS_);
  const double r = rampS_ > 0.0 ? std::clamp(timeS_ / rampS_, 0.0, 1.0) : 1.0;
  for (std::size_t i = 0; i < lola::kJointCount; ++i) {
    position[i] = from_[i] + b * (to_[i] - from_[i]);
    stiffness[i] = stiffnessFrom_[i] + r * (stiffnessTo_[i] - stiffnessFrom_[i]);
  }
}

}  // namespace naokick::motion

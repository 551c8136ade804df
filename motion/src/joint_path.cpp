#include "naokick/motion/joint_path.hpp"

#include <algorithm>
#include <cmath>

#include "naokick/model/minimum_jerk.hpp"

namespace naokick::motion {

void JointPath::start(const JointAngles& from, std::span<const JointAngles> waypoints,
                      double minDurationS, const JointStiffness& stiffnessFrom,
                      const JointStiffness& stiffnessTo, double stiffnessRampS,
                      const model::JointLimits& limits, double speedFraction) {
  from_ = from;
  waypoints_ = waypoints;
  stiffnessFrom_ = stiffnessFrom;
  stiffnessTo_ = stiffnessTo;
  durationS_ = minDurationS;
  // The path parameter runs over the segments at n × the minimum-jerk slope, so a segment's
  // joint speed peaks at most at 1.875 · n · Δq / T.
  const auto segments = static_cast<double>(waypoints.size());
  for (std::size_t k = 0; k < waypoints.size(); ++k) {
    for (std::size_t i = 0; i < lola::kJointCount; ++i) {
      const double allowed = limits[i].maxSpeedRadPerS(speedFraction);
      const double delta = std::abs(node(k + 1)[i] - node(k)[i]);
      durationS_ = std::max(durationS_, model::kMinimumJerkPeakSlope * segments * delta / allowed);
    }
  }
  // Whole cycles, so that the last step lands exactly on the last waypoint.
  durationS_ = std::max(kCycleS, std::ceil(durationS_ / kCycleS) * kCycleS);
  rampS_ = stiffnessRampS;
  timeS_ = 0.0;
}

void JointPath::step(JointAngles& position, JointStiffness& stiffness) {
  timeS_ += kCycleS;
  const double r = rampS_ > 0.0 ? std::clamp(timeS_ / rampS_, 0.0, 1.0) : 1.0;
  for (std::size_t i = 0; i < lola::kJointCount; ++i)
    stiffness[i] = stiffnessFrom_[i] + r * (stiffnessTo_[i] - stiffnessFrom_[i]);
  if (waypoints_.empty()) {
    position = from_;
    return;
  }
  const double u = model::minimumJerk(timeS_ / durationS_) * static_cast<double>(waypoints_.size());
  const std::size_t k = std::min(static_cast<std::size_t>(u), waypoints_.size() - 1);
  const double b = u - static_cast<double>(k);
  const JointAngles& a = node(k);
  const JointAngles& c = node(k + 1);
  for (std::size_t i = 0; i < lola::kJointCount; ++i) position[i] = a[i] + b * (c[i] - a[i]);
}

}  // namespace naokick::motion

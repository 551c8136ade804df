#pragma once
// The last step of every tick: whatever a motion asked for, what goes to the robot stays inside
// the joint limits, moves no joint faster than it can, and never carries NaN/inf.

#include <cstdint>

#include "naokick/lola/frames.hpp"
#include "naokick/model/joint_limits.hpp"
#include "naokick/motion/motion_config.hpp"

namespace naokick::motion {

struct SafetyCounters {
  std::uint64_t clamped = 0;      // joint values pulled back inside their limits (by > 1e-6 rad)
  std::uint64_t rateLimited = 0;  // joint steps cut to the joint's speed
  std::uint64_t nonFinite = 0;    // NaN/inf replaced by the last safe value
  std::uint64_t stiffnessLimited = 0;
};

class SafetyFilter {
 public:
  SafetyFilter(const model::JointLimits& limits, const SafetyConfig& safety);

  /// Starts from where the robot is: the next command may move at most one step from here.
  /// Real-time safe.
  void reset(const lola::JointArray<float>& positionRad, const lola::JointArray<float>& stiffness);
  /// Real-time safe. Filters position and stiffness of `cmd` in place.
  void apply(lola::ActuatorFrame& cmd);

  const lola::JointArray<float>& lastPosition() const { return lastPosition_; }
  const lola::JointArray<float>& lastStiffness() const { return lastStiffness_; }
  /// The largest position step per tick allowed for each joint.
  const lola::JointArray<float>& maxStep() const { return maxStep_; }
  const SafetyCounters& counters() const { return counters_; }

 private:
  lola::JointArray<float> maxStep_;
  lola::JointArray<float> minF_;  // the limits as floats, rounded inwards
  lola::JointArray<float> maxF_;
  float maxStiffnessStep_;
  lola::JointArray<float> lastPosition_;
  lola::JointArray<float> lastStiffness_;
  SafetyCounters counters_;
};

}  // namespace naokick::motion

#pragma once
// A whole-body joint move from one pose to another with a minimum-jerk profile (zero velocity
// and acceleration at both ends), together with a linear stiffness ramp.

#include "naokick/config/joint_limits.hpp"
#include "naokick/motion/motion_config.hpp"

namespace naokick::motion {

/// Minimum-jerk blend 10s³ − 15s⁴ + 6s⁵ of s ∈ [0, 1]; its peak slope is 1.875 (at s = ½).
double minimumJerk(double s);
inline constexpr double kMinimumJerkPeakSlope = 1.875;

class JointMotion {
 public:
  /// Real-time safe. Plans the move; it lasts at least `minDurationS`, longer where some joint
  /// would otherwise exceed `speedFraction` of its no-load speed.
  void start(const JointAngles& from, const JointAngles& to, double minDurationS,
             const JointStiffness& stiffnessFrom, const JointStiffness& stiffnessTo,
             double stiffnessRampS, const config::JointLimits& limits, double speedFraction);

  /// Real-time safe. Advances by one cycle and writes the pose and stiffness for the new time.
  void step(JointAngles& position, JointStiffness& stiffness);

  bool done() const { return timeS_ >= durationS_ && timeS_ >= rampS_; }
  double durationS() const { return durationS_; }
  double timeS() const { return timeS_; }
  const JointAngles& target() const { return to_; }

 private:
  JointAngles from_;
  JointAngles to_;
  JointStiffness stiffnessFrom_;
  JointStiffness stiffnessTo_;
  double durationS_ = 0.0;
  double rampS_ = 0.0;
  double timeS_ = 0.0;
};

}  // namespace naokick::motion

#pragma once
// A whole-body joint move from one pose to another with a minimum-jerk profile (zero velocity
// and acceleration at both ends), together with a linear stiffness ramp: a JointPath with its
// one waypoint kept here.

#include "naokick/model/joint_limits.hpp"
#include "naokick/motion/joint_path.hpp"
#include "naokick/motion/motion_config.hpp"

namespace naokick::motion {

class JointMotion {
 public:
  JointMotion() = default;
  // The path points into this object: a copy would point into the original.
  JointMotion(const JointMotion&) = delete;
  JointMotion& operator=(const JointMotion&) = delete;

  /// Real-time safe. Plans the move; it lasts at least `minDurationS`, longer where some joint
  /// would otherwise exceed `speedFraction` of its no-load speed.
  void start(const JointAngles& from, const JointAngles& to, double minDurationS,
             const JointStiffness& stiffnessFrom, const JointStiffness& stiffnessTo,
             double stiffnessRampS, const model::JointLimits& limits, double speedFraction);

  /// Real-time safe. Advances by one cycle and writes the pose and stiffness for the new time.
  void step(JointAngles& position, JointStiffness& stiffness);

  bool done() const { return path_.done(); }
  double durationS() const { return path_.durationS(); }
  double timeS() const { return path_.timeS(); }
  const JointAngles& target() const { return to_; }

 private:
  JointAngles to_{};
  JointPath path_;
};

}  // namespace naokick::motion

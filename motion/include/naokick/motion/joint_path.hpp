#pragma once
// A whole-body joint move through a fixed list of waypoints: one minimum-jerk profile over the
// whole path (at rest at both ends), the pose piecewise linear between consecutive waypoints,
// together with a linear stiffness ramp. For moves whose straight joint-space line would be
// unsafe, like the sit-down, whose waypoints each hold the CoM over the feet.

#include <span>

#include "naokick/model/joint_limits.hpp"
#include "naokick/motion/motion_config.hpp"

namespace naokick::motion {

class JointPath {
 public:
  /// Real-time safe (no copy of the waypoints: they must outlive the move). Plans the move from
  /// `from` through every waypoint to the last; it lasts at least `minDurationS`, longer where
  /// some joint would otherwise exceed `speedFraction` of its no-load speed on some segment.
  /// With no waypoints it holds `from`.
  void start(const JointAngles& from, std::span<const JointAngles> waypoints, double minDurationS,
             const JointStiffness& stiffnessFrom, const JointStiffness& stiffnessTo,
             double stiffnessRampS, const model::JointLimits& limits, double speedFraction);

  /// Real-time safe. Advances by one cycle and writes the pose and stiffness for the new time.
  void step(JointAngles& position, JointStiffness& stiffness);

  bool done() const { return timeS_ >= durationS_ && timeS_ >= rampS_; }
  double durationS() const { return durationS_; }
  double timeS() const { return timeS_; }

 private:
  const JointAngles& node(std::size_t k) const { return k == 0 ? from_ : waypoints_[k - 1]; }

  JointAngles from_;
  std::span<const JointAngles> waypoints_;
  JointStiffness stiffnessFrom_;
  JointStiffness stiffnessTo_;
  double durationS_ = 0.0;
  double rampS_ = 0.0;
  double timeS_ = 0.0;
};

}  // namespace naokick::motion

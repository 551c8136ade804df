#pragma once
// The sit-down's waypoints: from the stand down to a crouch, each pose by leg IK with the soles
// flat and the whole-body CoM held over the centre of the feet, the upper body blended from the
// stand's to the sit's. A straight joint-space move to a sitting pose carries the CoM over the
// toes on the way (the physics body tips forward on it, docs/physics.md); this path does not.

#include <string>
#include <vector>

#include "naokick/model/joint_limits.hpp"
#include "naokick/model/robot_model.hpp"
#include "naokick/motion/motion_config.hpp"

namespace naokick::motion {

/// `count` poses: waypoint k (1…count) has hip height, torso pitch and CoM offset blended k/count
/// of the way from model.stand to `crouch`, and the upper body the same way from
/// `standPosture`'s to `sitUpperBody`'s (its leg entries are ignored). The last is the crouch.
/// Throws config::ConfigError naming `where` and the waypoint if one is unreachable. Not
/// real-time safe.
std::vector<JointAngles> sitDownWaypoints(const model::RobotModel& model,
                                          const model::JointLimits& limits,
                                          const JointAngles& standPosture,
                                          const JointAngles& sitUpperBody,
                                          const model::StandNumbers& crouch, int count,
                                          const std::string& where);

}  // namespace naokick::motion

#pragma once
// The robot's body as const data, loaded once: the kinematic model (nao_v6.yaml), the joint
// limits (joints.yaml) and the stand posture they give. Everything that needs the body — the tick,
// the kick planner, the cameras, fakelola's physics body, the tools — takes a `const Robot&`.

#include "naokick/config/config_dir.hpp"
#include "naokick/model/joint_angles.hpp"
#include "naokick/model/joint_limits.hpp"
#include "naokick/model/robot_model.hpp"

namespace naokick::model {

struct Robot {
  RobotModel model;
  JointLimits limits;
  /// nao_v6.yaml's stand: its upper body, the legs by IK (standPosture).
  JointAngles standRad{};
};

/// Loads nao_v6.yaml and joints.yaml from `configDir` (with its per-robot overrides). Throws
/// config::ConfigError naming the file and the key at fault. Not real-time safe.
Robot loadRobot(const config::ConfigDir& configDir);

}  // namespace naokick::model

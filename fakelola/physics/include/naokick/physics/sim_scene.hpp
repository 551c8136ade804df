#pragma once
// Everything the simulated body is made from, loaded from one config directory: the robot
// model (nao_v6.yaml, the foot's front contour included), the joint limits (joints.yaml), the
// physics (physics.yaml), the stand posture, and the MJCF scene written from them.

#include <filesystem>
#include <string>

#include "naokick/model/joint_limits.hpp"
#include "naokick/model/robot_model.hpp"
#include "naokick/physics/physics_config.hpp"
#include "naokick/physics/sim_body.hpp"

namespace naokick::physics {

struct SimScene {
  model::RobotModel robot;
  model::JointLimits limits;
  PhysicsConfig physics;
  /// The stand posture (arms hanging, legs by IK) and the torso placed so that {R} of the
  /// stand is the world frame: the soles flat on the ground around the origin.
  BodyPose stand;
  std::string mjcf;
};

/// Throws config::ConfigError naming the file and key at fault. Not real-time safe.
SimScene loadSimScene(const std::filesystem::path& configDir);

}  // namespace naokick::physics

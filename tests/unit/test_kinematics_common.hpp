#pragma once
// The real robot model and joint limits for the kinematics tests, and small helpers.

#include <random>

#include "naokick/model/forward_kinematics.hpp"
#include "naokick/model/joint_limits.hpp"
#include "naokick/model/robot_model.hpp"

namespace naokick::model::test {

inline const RobotModel& model() {
  static const RobotModel m =
      loadRobotModel(std::filesystem::path(NAOKICK_CONFIG_DIR) / "nao_v6.yaml");
  return m;
}

inline const model::JointLimits& limits() {
  static const model::JointLimits l =
      model::loadJointLimits(std::filesystem::path(NAOKICK_CONFIG_DIR) / "joints.yaml");
  return l;
}

/// Uniform inside one leg's limits.
inline LegAngles randomLeg(std::mt19937_64& rng, Side side) {
  LegAngles q{};
  for (std::size_t i = 0; i < kLegJointCount; ++i) {
    const model::JointLimit& l = limits()[lolaJoint(side, static_cast<LegJoint>(i))];
    q[i] = std::uniform_real_distribution<double>(l.minRad, l.maxRad)(rng);
  }
  return q;
}

/// Left-leg angles mirrored to the right leg (roll angles change sign).
inline LegAngles mirrored(LegAngles q) {
  q[index(LegJoint::HipRoll)] = -q[index(LegJoint::HipRoll)];
  q[index(LegJoint::AnkleRoll)] = -q[index(LegJoint::AnkleRoll)];
  return q;
}

}  // namespace naokick::model::test

#pragma once
// Can the swing leg's motors follow the plan? The torque each swing-leg joint must give to move
// the links below it as planned — their weight, their accelerations in {R} (the torso's own
// motion included) and their rotational inertia — plus its rotor's reflected inertia, against
// what its motor gives at that speed: stall × (1 − |ω|/ω₀) while it drives the motion, the
// whole stall torque while it brakes (nao_v6.yaml `motors`, joints.yaml speeds). A servo asked
// for more lags its command, and at the kick's speed the lag bends the foot's path
// (docs/kick.md). Velocities and accelerations come from differences of three consecutive poses.
// The links' gyroscopic terms (ω × Iω) are left out, as is HipYawPitch: one motor drives both
// legs' HipYawPitch, and the support leg's share of it is not the swing's to judge.

#include <Eigen/Geometry>
#include <array>

#include "naokick/model/forward_kinematics.hpp"
#include "naokick/model/joint_limits.hpp"
#include "naokick/model/robot_model.hpp"

namespace naokick::kick {

/// One leg's link frames in {R} (the joint frames of model::legLinkFramesInTorso) and its angles.
struct LegState {
  std::array<Eigen::Isometry3d, model::kLegJointCount> linkInRobot{};
  model::LegAngles q{};
};
LegState legStateOf(const model::RobotModel& m, model::Side side,
                    const Eigen::Isometry3d& torsoInRobot, const model::JointAngles& q);

/// Per leg joint (chain order) at one instant: the torque its motor must give (N·m, about the
/// joint's axis, positive along it), the joint's speed and its motor's load.
struct LegTorques {
  std::array<double, model::kLegJointCount> torqueNm{};
  std::array<double, model::kLegJointCount> speedRadPerS{};
  /// |τ| over what the motor gives at that speed (1 = all of it; HipYawPitch 0, not judged).
  std::array<double, model::kLegJointCount> load{};
};

/// The torques at the middle of three states taken at t0 < t1 < t2 (s).
LegTorques legTorquesAt(const model::RobotModel& m, const model::JointLimits& limits,
                        model::Side side, const LegState& s0, double t0, const LegState& s1,
                        double t1, const LegState& s2, double t2);

/// |τ| over the torque a motor of this stall torque and no-load speed gives at speed ω: along
/// the motion stall × (1 − |ω|/ω₀) (infinite at or past ω₀), against it the stall torque.
double motorLoad(double torqueNm, double speedRadPerS, double stallTorqueNm,
                 double noLoadSpeedRadPerS);

}  // namespace naokick::kick

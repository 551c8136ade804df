#pragma once
// Forward kinematics of every chain in the torso frame (x forward, y left, z up; hips at
// (0, ±0.050, −0.085)). All zero = straight legs, arms forward, head straight. Free functions
// over a const RobotModel; fixed-size Eigen types; real-time safe (no allocation, no locks).

#include <Eigen/Geometry>
#include <array>

#include "naokick/lola/joints.hpp"
#include "naokick/model/joint_angles.hpp"
#include "naokick/model/robot_model.hpp"

namespace naokick::model {

/// Position of a leg joint in LegAngles, in chain order.
enum class LegJoint : std::size_t {
  HipYawPitch,
  HipRoll,
  HipPitch,
  KneePitch,
  AnklePitch,
  AnkleRoll
};
inline constexpr std::size_t kLegJointCount = 6;
/// One leg's angles in chain order (rad): hip yaw-pitch, hip roll, hip pitch, knee, ankle pitch,
/// ankle roll.
using LegAngles = std::array<double, kLegJointCount>;

constexpr std::size_t index(LegJoint j) { return static_cast<std::size_t>(j); }

/// The LoLA joint behind a leg joint. Both legs' HipYawPitch is Joint::LHipYawPitch (one motor).
constexpr lola::Joint lolaJoint(Side side, LegJoint j) {
  using lola::Joint;
  if (j == LegJoint::HipYawPitch) return Joint::LHipYawPitch;
  const std::size_t first =
      side == Side::Left ? lola::index(Joint::LHipRoll) : lola::index(Joint::RHipRoll);
  return static_cast<Joint>(first + index(j) - 1);
}

/// One leg's angles taken out of the 25 LoLA joints. Real-time safe.
LegAngles legAngles(const JointAngles& q, Side side);
/// Writes one leg's angles into the 25 LoLA joints (HipYawPitch into index 7). Real-time safe.
void setLegAngles(JointAngles& q, Side side, const LegAngles& leg);

/// Frames of the six leg links in the torso frame, in chain order (each at its joint, after
/// its rotation). Real-time safe.
std::array<Eigen::Isometry3d, kLegJointCount> legLinkFramesInTorso(const RobotModel& model,
                                                                   Side side, const LegAngles& leg);
/// The sole frame (on the sole below the ankle-roll axis; x forward, z out of the foot's top)
/// in the torso frame. Real-time safe.
Eigen::Isometry3d soleInTorso(const RobotModel& model, Side side, const LegAngles& leg);

/// Arm links in chain order: ShoulderPitch, ShoulderRoll, ElbowYaw, ElbowRoll, WristYaw.
struct ArmAngles {
  double shoulderPitchRad = 0.0;
  double shoulderRollRad = 0.0;
  double elbowYawRad = 0.0;
  double elbowRollRad = 0.0;
  double wristYawRad = 0.0;
};
/// One arm's angles taken out of the 25 LoLA joints. Real-time safe.
ArmAngles armAngles(const JointAngles& q, Side side);
/// Frames of the five arm links in the torso frame. Real-time safe.
std::array<Eigen::Isometry3d, kArmLinkCount> armLinkFramesInTorso(const RobotModel& model,
                                                                  Side side, const ArmAngles& arm);
/// The hand's reference point (wrist + hand offset), oriented like the WristYaw frame, in the
/// torso frame. Real-time safe.
Eigen::Isometry3d handInTorso(const RobotModel& model, Side side, const ArmAngles& arm);

/// HeadYaw frame [0] and HeadPitch frame [1] in the torso frame. Real-time safe.
std::array<Eigen::Isometry3d, 2> headLinkFramesInTorso(const RobotModel& model, double headYawRad,
                                                       double headPitchRad);
/// A camera frame (x along the optical axis, y left, z up) in the torso frame. Real-time safe.
Eigen::Isometry3d cameraInTorso(const RobotModel& model, Camera camera, double headYawRad,
                                double headPitchRad);

}  // namespace naokick::model

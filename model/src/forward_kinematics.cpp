#include "naokick/model/forward_kinematics.hpp"

#include "naokick/model/rotation.hpp"

namespace naokick::model {
namespace {

using lola::Joint;

Eigen::Isometry3d rotation(const Eigen::Matrix3d& r) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = r;
  return t;
}

Eigen::Isometry3d translation(double x, double y, double z) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(x, y, z);
  return t;
}

}  // namespace

LegAngles legAngles(const JointAngles& q, Side side) {
  LegAngles leg{};
  for (std::size_t i = 0; i < kLegJointCount; ++i)
    leg[i] = q[lolaJoint(side, static_cast<LegJoint>(i))];
  return leg;
}

void setLegAngles(JointAngles& q, Side side, const LegAngles& leg) {
  for (std::size_t i = 0; i < kLegJointCount; ++i)
    q[lolaJoint(side, static_cast<LegJoint>(i))] = leg[i];
}

std::array<Eigen::Isometry3d, kLegJointCount> legLinkFramesInTorso(const RobotModel& model,
                                                                   Side side,
                                                                   const LegAngles& leg) {
  std::array<Eigen::Isometry3d, kLegJointCount> f;
  Eigen::Isometry3d pelvis = Eigen::Isometry3d::Identity();
  pelvis.translation() = model.hipInTorsoM(side);
  pelvis.linear() =
      Eigen::AngleAxisd(leg[index(LegJoint::HipYawPitch)], model.hipYawPitchAxisOf(side))
          .toRotationMatrix();
  f[0] = pelvis;
  f[1] = f[0] * rotation(rotX(leg[index(LegJoint::HipRoll)]));
  f[2] = f[1] * rotation(rotY(leg[index(LegJoint::HipPitch)]));
  f[3] = f[2] * translation(0.0, 0.0, -model.thighLengthM) *
         rotation(rotY(leg[index(LegJoint::KneePitch)]));
  f[4] = f[3] * translation(0.0, 0.0, -model.tibiaLengthM) *
         rotation(rotY(leg[index(LegJoint::AnklePitch)]));
  f[5] = f[4] * rotation(rotX(leg[index(LegJoint::AnkleRoll)]));
  return f;
}

Eigen::Isometry3d soleInTorso(const RobotModel& model, Side side, const LegAngles& leg) {
  return legLinkFramesInTorso(model, side, leg)[5] * translation(0.0, 0.0, -model.footHeightM);
}

ArmAngles armAngles(const JointAngles& q, Side side) {
  const bool left = side == Side::Left;
  return {q[left ? Joint::LShoulderPitch : Joint::RShoulderPitch],
          q[left ? Joint::LShoulderRoll : Joint::RShoulderRoll],
          q[left ? Joint::LElbowYaw : Joint::RElbowYaw],
          q[left ? Joint::LElbowRoll : Joint::RElbowRoll],
          q[left ? Joint::LWristYaw : Joint::RWristYaw]};
}

std::array<Eigen::Isometry3d, kArmLinkCount> armLinkFramesInTorso(const RobotModel& model,
                                                                  Side side, const ArmAngles& arm) {
  const double s = sideSign(side);
  std::array<Eigen::Isometry3d, kArmLinkCount> f;
  f[0] = translation(0.0, s * model.shoulderOffsetYM, model.shoulderOffsetZM) *
         rotation(rotY(arm.shoulderPitchRad));
  f[1] = f[0] * rotation(rotZ(arm.shoulderRollRad));
  f[2] = f[1] * translation(model.upperArmLengthM, s * model.elbowOffsetYM, 0.0) *
         rotation(rotX(arm.elbowYawRad));
  f[3] = f[2] * rotation(rotZ(arm.elbowRollRad));
  f[4] = f[3] * translation(model.lowerArmLengthM, 0.0, 0.0) * rotation(rotX(arm.wristYawRad));
  return f;
}

Eigen::Isometry3d handInTorso(const RobotModel& model, Side side, const ArmAngles& arm) {
  return armLinkFramesInTorso(model, side, arm)[4] *
         translation(model.handOffsetXM, 0.0, model.handOffsetZM);
}

std::array<Eigen::Isometry3d, 2> headLinkFramesInTorso(const RobotModel& model, double headYawRad,
                                                       double headPitchRad) {
  std::array<Eigen::Isometry3d, 2> f;
  f[0] = translation(0.0, 0.0, model.neckOffsetZM) * rotation(rotZ(headYawRad));
  f[1] = f[0] * rotation(rotY(headPitchRad));
  return f;
}

Eigen::Isometry3d cameraInTorso(const RobotModel& model, Camera camera, double headYawRad,
                                double headPitchRad) {
  const CameraMount& c = model.camera(camera);
  return headLinkFramesInTorso(model, headYawRad, headPitchRad)[1] * translation(c.xM, 0.0, c.zM) *
         rotation(rotY(c.pitchDownRad));
}

}  // namespace naokick::model

// The generated MuJoCo scene against the project's kinematic model: the same mass, the same
// CoM, the same soles wherever the joints are. A wrong axis, offset or frame in the MJCF
// writer shows here.

#include <gtest/gtest.h>

#include <random>

#include "naokick/model/center_of_mass.hpp"
#include "naokick/model/forward_kinematics.hpp"
#include "naokick/physics/nao_mjcf.hpp"
#include "naokick/physics/sim_body.hpp"
#include "naokick/physics/sim_scene.hpp"

namespace naokick::physics {
namespace {

namespace kin = model;

const SimScene& scene() {
  static const SimScene s = loadSimScene(NAOKICK_CONFIG_DIR);
  return s;
}

TEST(PhysicsModel, TotalMassIsTheKinematicModels) {
  SimBody body(scene().mjcf, scene().physics, scene().limits, scene().robot.motors);
  const double expected = kin::totalMassKg(scene().robot);
  EXPECT_NEAR(body.totalMassKg(), expected, 0.01 * expected);
  EXPECT_NEAR(body.totalMassKg(), expected, 1e-6) << "the MJCF carries every link's mass";
  EXPECT_NEAR(expected, 5.36, 0.05) << "facts §3: total about 5.36 kg";
}

TEST(PhysicsModel, StandIsOnTheGroundAroundTheOrigin) {
  SimBody body(scene().mjcf, scene().physics, scene().limits, scene().robot.motors);
  body.reset(scene().stand, {0.5, 0.0});
  // The soles at z = 0: the torso is at the stand's hip height + hip offset.
  const double torsoZ = body.torsoInWorld().translation().z();
  EXPECT_NEAR(torsoZ, scene().robot.stand.hipHeightM + scene().robot.hipOffsetZM, 0.005);
  EXPECT_NEAR(body.ballPositionM().z(), scene().physics.ballRadiusM, 1e-9);
}

/// CoM and soles of MuJoCo against the kinematics at the stand and at random poses.
TEST(PhysicsModel, ComAndSolesMatchTheKinematicsAtRandomPoses) {
  SimBody body(scene().mjcf, scene().physics, scene().limits, scene().robot.motors);
  std::mt19937 rng(7);
  const auto& limits = scene().limits;
  for (int trial = 0; trial < 20; ++trial) {
    BodyPose pose = scene().stand;
    if (trial > 0) {
      for (std::size_t i = 0; i < lola::kJointCount; ++i) {
        std::uniform_real_distribution<double> u(limits[i].minRad, limits[i].maxRad);
        pose.jointsRad[i] = u(rng);
      }
    }
    pose.torsoInWorld = Eigen::Isometry3d::Identity();
    pose.torsoInWorld.translation() = Eigen::Vector3d(0.0, 0.0, 1.0);  // in the air: no contact
    body.reset(pose, {3.0, 3.0});
    const Eigen::Vector3d comSim = body.comInWorldM() - pose.torsoInWorld.translation();
    const Eigen::Vector3d comKin = kin::comInTorso(scene().robot, pose.jointsRad);
    // 1 % of the stand's CoM height (≈ 0.26 m): 2.6 mm; the two should agree far better.
    EXPECT_LT((comSim - comKin).norm(), 1e-6) << "trial " << trial;
    const double comHeight = 0.26;
    EXPECT_LT((comSim - comKin).norm(), 0.01 * comHeight) << "trial " << trial;
    for (const kin::Side side : {kin::Side::Left, kin::Side::Right}) {
      const Eigen::Isometry3d kinFoot =
          kin::legLinkFramesInTorso(scene().robot, side, kin::legAngles(pose.jointsRad, side))[5];
      const Eigen::Isometry3d simFoot =
          pose.torsoInWorld.inverse() * body.footInWorld(side == kin::Side::Left);
      EXPECT_LT((simFoot.translation() - kinFoot.translation()).norm(), 1e-6) << "trial " << trial;
      EXPECT_LT((simFoot.linear() - kinFoot.linear()).norm(), 1e-6) << "trial " << trial;
    }
  }
}

TEST(PhysicsModel, MjcfNamesEveryMotorAndTheCoupledHip) {
  const std::string& xml = scene().mjcf;
  for (std::size_t i = 0; i < lola::kJointCount; ++i) {
    const auto j = static_cast<lola::Joint>(i);
    if (j == lola::Joint::LHand || j == lola::Joint::RHand) continue;
    EXPECT_NE(xml.find("<motor name=\"" + std::string(lola::name(j)) + "\""), std::string::npos)
        << lola::name(j);
  }
  EXPECT_NE(xml.find(R"(joint1="RHipYawPitch" joint2="LHipYawPitch")"), std::string::npos);
}

// The links' inertia tensors are the URDF's (nao_v6.yaml), the right side mirrored; only the
// head, which the V5 URDF does not have at the V6's mass, is still a box.
TEST(PhysicsModel, LinksCarryTheUrdfInertiasTheRightSideMirrored) {
  const auto& robot = scene().robot;
  const auto& lThigh = robot.leg[0][2];
  const auto& rThigh = robot.leg[1][2];
  ASSERT_TRUE(lThigh.inertiaKgM2 && rThigh.inertiaKgM2);
  EXPECT_DOUBLE_EQ((*lThigh.inertiaKgM2)(0, 0), 5.09844e-04);  // the URDF's LThigh ixx
  EXPECT_DOUBLE_EQ((*lThigh.inertiaKgM2)(0, 2), 5.64129e-05);
  EXPECT_DOUBLE_EQ((*rThigh.inertiaKgM2)(0, 1), -(*lThigh.inertiaKgM2)(0, 1));
  EXPECT_DOUBLE_EQ((*rThigh.inertiaKgM2)(1, 2), -(*lThigh.inertiaKgM2)(1, 2));
  EXPECT_DOUBLE_EQ((*rThigh.inertiaKgM2)(0, 2), (*lThigh.inertiaKgM2)(0, 2));
  EXPECT_FALSE(robot.head.inertiaKgM2);
  for (const auto& side : robot.leg)
    for (const auto& l : side) EXPECT_TRUE(l.inertiaKgM2);
  for (const auto& side : robot.arm)
    for (const auto& l : side) EXPECT_TRUE(l.inertiaKgM2);
  const std::string& xml = scene().mjcf;
  EXPECT_NE(
      xml.find(
          R"(fullinertia="0.000509844 0.000465358 0.000301098 -2.11296e-06 5.64129e-05 7.91029e-06")"),
      std::string::npos)
      << "the right thigh, in MuJoCo's order (xx yy zz xy xz yz)";
  std::size_t boxes = 0;
  for (std::size_t at = xml.find("diaginertia"); at != std::string::npos;
       at = xml.find("diaginertia", at + 1))
    ++boxes;
  EXPECT_EQ(boxes, 2U) << "the head's box and the ball";
  SimBody body(scene().mjcf, scene().physics, scene().limits,
               scene().robot.motors);  // MuJoCo accepts every tensor
}

}  // namespace
}  // namespace naokick::physics

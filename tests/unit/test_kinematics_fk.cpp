// Forward kinematics against poses worked out by hand, and mirror symmetry.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "naokick/model/rotation.hpp"
#include "test_kinematics_common.hpp"

namespace naokick::model {
namespace {

using test::model;

constexpr double kTol = 1e-12;
const double kL1 = 0.100;
const double kL2 = 0.1029;
const double kFoot = 0.04519;
const double kLeg = kL1 + kL2 + kFoot;

void expectVecNear(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double tol = kTol) {
  EXPECT_LT((a - b).norm(), tol) << "got " << a.transpose() << "\nexpected " << b.transpose();
}

void expectRotNear(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b, double tol = kTol) {
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), tol) << "got\n" << a << "\nexpected\n" << b;
}

TEST(ForwardKinematics, ZeroPoseSoleIsStraightBelowTheHip) {
  for (const Side side : {Side::Left, Side::Right}) {
    const Eigen::Isometry3d sole = soleInTorso(model(), side, LegAngles{});
    expectVecNear(sole.translation(),
                  {0.0, sideSign(side) * 0.05, -0.085 - 0.1 - 0.1029 - 0.04519});
    expectRotNear(sole.linear(), Eigen::Matrix3d::Identity());
  }
}

TEST(ForwardKinematics, PureKneeBend) {
  for (const Side side : {Side::Left, Side::Right}) {
    for (const double k : {0.3, 1.0, 2.0}) {
      LegAngles q{};
      q[index(LegJoint::KneePitch)] = k;
      const Eigen::Isometry3d sole = soleInTorso(model(), side, q);
      // Knee at (0, ±0.05, −0.185); tibia and foot swing back about y.
      expectVecNear(sole.translation(), {-(kL2 + kFoot) * std::sin(k), sideSign(side) * 0.05,
                                         -0.085 - kL1 - (kL2 + kFoot) * std::cos(k)});
      expectRotNear(sole.linear(), rotY(k));
    }
  }
}

TEST(ForwardKinematics, PureHipRoll) {
  for (const Side side : {Side::Left, Side::Right}) {
    for (const double r : {-0.3, 0.25}) {
      LegAngles q{};
      q[index(LegJoint::HipRoll)] = r;
      const Eigen::Isometry3d sole = soleInTorso(model(), side, q);
      expectVecNear(sole.translation(),
                    {0.0, sideSign(side) * 0.05 + kLeg * std::sin(r), -0.085 - kLeg * std::cos(r)});
      expectRotNear(sole.linear(), rotX(r));
    }
  }
}

TEST(ForwardKinematics, HipYawPitchAloneTurnsAboutTheTiltedAxis) {
  for (const double t : {-0.9, 0.5}) {
    LegAngles q{};
    q[index(LegJoint::HipYawPitch)] = t;
    // Rodrigues by hand for v = (0, 0, −L) about u = (0, 1/√2, ∓1/√2).
    const Eigen::Vector3d offsetLeft(-kLeg * std::sin(t) / std::sqrt(2.0),
                                     kLeg * (1.0 - std::cos(t)) / 2.0,
                                     -kLeg * (1.0 + std::cos(t)) / 2.0);
    const Eigen::Isometry3d left = soleInTorso(model(), Side::Left, q);
    expectVecNear(left.translation(), Eigen::Vector3d(0.0, 0.05, -0.085) + offsetLeft);
    // The same motor value turns the right leg as the mirror image.
    const Eigen::Isometry3d right = soleInTorso(model(), Side::Right, q);
    expectVecNear(right.translation(),
                  Eigen::Vector3d(0.0, -0.05, -0.085) +
                      Eigen::Vector3d(offsetLeft.x(), -offsetLeft.y(), offsetLeft.z()));
    // The axis itself is left alone by the rotation.
    const Eigen::Vector3d u(0.0, std::sqrt(0.5), -std::sqrt(0.5));
    expectVecNear(left.linear() * u, u);
  }
}

TEST(ForwardKinematics, LeftWithMirroredAnglesIsTheMirroredRight) {
  std::mt19937_64 rng(7);
  const Eigen::Matrix3d mirror = Eigen::Vector3d(1.0, -1.0, 1.0).asDiagonal();
  for (int i = 0; i < 1000; ++i) {
    const LegAngles left = test::randomLeg(rng, Side::Left);
    const Eigen::Isometry3d l = soleInTorso(model(), Side::Left, left);
    const Eigen::Isometry3d r = soleInTorso(model(), Side::Right, test::mirrored(left));
    expectVecNear(r.translation(), mirror * l.translation());
    expectRotNear(r.linear(), mirror * l.linear() * mirror);
  }
}

TEST(ForwardKinematics, LegAnglesComeFromTheRightLoLAIndices) {
  JointAngles q{};
  for (std::size_t i = 0; i < q.size(); ++i) q[i] = 0.01 * static_cast<double>(i);
  const LegAngles right = legAngles(q, Side::Right);
  EXPECT_DOUBLE_EQ(right[index(LegJoint::HipYawPitch)], q[lola::Joint::LHipYawPitch]);
  EXPECT_DOUBLE_EQ(right[index(LegJoint::HipRoll)], q[lola::Joint::RHipRoll]);
  EXPECT_DOUBLE_EQ(right[index(LegJoint::AnkleRoll)], q[lola::Joint::RAnkleRoll]);
  const LegAngles left = legAngles(q, Side::Left);
  EXPECT_DOUBLE_EQ(left[index(LegJoint::KneePitch)], q[lola::Joint::LKneePitch]);
  JointAngles back{};
  setLegAngles(back, Side::Left, left);
  setLegAngles(back, Side::Right, right);
  for (std::size_t i = 0; i < q.size(); ++i) {
    EXPECT_EQ(back[i], lola::isLegJoint(static_cast<lola::Joint>(i)) ? q[i] : 0.0) << i;
  }
}

TEST(ForwardKinematics, CamerasAtZeroAndWithTheHeadTurned) {
  const Eigen::Isometry3d top = cameraInTorso(model(), Camera::Top, 0.0, 0.0);
  expectVecNear(top.translation(), {0.05871, 0.0, 0.1265 + 0.06364});
  expectRotNear(top.linear(), rotY(1.2 * std::numbers::pi / 180.0), 1e-6);
  const Eigen::Isometry3d bottom = cameraInTorso(model(), Camera::Bottom, 0.0, 0.0);
  expectVecNear(bottom.translation(), {0.05071, 0.0, 0.1265 + 0.01774});
  expectRotNear(bottom.linear(), rotY(39.7 * std::numbers::pi / 180.0), 1e-6);
  // Yaw 90°: the camera looks left. Pitch 0.5 down: the mount swings about the HeadPitch axis.
  const Eigen::Isometry3d turned =
      cameraInTorso(model(), Camera::Bottom, std::numbers::pi / 2.0, 0.5);
  const Eigen::Vector3d mount = rotY(0.5) * Eigen::Vector3d(0.05071, 0.0, 0.01774);
  expectVecNear(turned.translation(), {-mount.y(), mount.x(), 0.1265 + mount.z()});
  expectVecNear(turned.linear().col(0),
                rotZ(std::numbers::pi / 2.0) * rotY(0.5 + 0.6928957) * Eigen::Vector3d::UnitX());
}

TEST(ForwardKinematics, HandAtZeroAndWithTheArmDown) {
  for (const Side side : {Side::Left, Side::Right}) {
    const double s = sideSign(side);
    const Eigen::Isometry3d zero = handInTorso(model(), side, ArmAngles{});
    expectVecNear(zero.translation(),
                  {0.105 + 0.05595 + 0.05775, s * (0.098 + 0.015), 0.100 + 0.01231});
    ArmAngles down;
    down.shoulderPitchRad = std::numbers::pi / 2.0;  // arm hanging: x of the arm points down
    const Eigen::Isometry3d hand = handInTorso(model(), side, down);
    expectVecNear(hand.translation(),
                  {0.01231, s * (0.098 + 0.015), 0.100 - (0.105 + 0.05595 + 0.05775)});
  }
}

TEST(Rotation, RpyRoundTrip) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Vector3d rpy(u(rng) * 2.0, u(rng), u(rng) * 2.0);
    expectVecNear(rpyFromRotation(rotationFromRpy(rpy)), rpy, 1e-12);
  }
  expectRotNear(rotationFromRpy({0.1, 0.2, 0.3}), rotZ(0.3) * rotY(0.2) * rotX(0.1));
  EXPECT_NEAR(rotationAngleBetweenRad(rotX(0.1), rotX(0.1 + 1e-10)), 1e-10, 1e-15);
}

}  // namespace
}  // namespace naokick::model

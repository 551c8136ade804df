#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "kick_fixture.hpp"
#include "naokick/kick/foot_contact.hpp"
#include "naokick/kick/kick_config.hpp"
#include "naokick/kick/kick_geometry.hpp"
#include "naokick/model/rotation.hpp"

namespace naokick::kick {
namespace {

using model::rotationFromRpy;
using model::rotX;
using model::rotZ;

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kRightSoleYInRobot = -0.05;
constexpr double kHeight = 0.0225;
const Eigen::Matrix3d kFlat = Eigen::Matrix3d::Identity();

const FootContour& shippedContour() { return test::footFront(); }

double tableIITheta() { return kickAngleRad({0.15, -0.05, 0.0325}, {2.0, 0.6, 0.0325}); }

/// The normal's horizontal component across K: zero at the contact.
double acrossK(const Eigen::Vector3d& n, double theta) {
  return n.dot(Eigen::Vector3d(-std::sin(theta), std::cos(theta), 0.0));
}

TEST(FootContact, TableIIMeetsTheInnerSideAtTheDesignNumbers) {
  const double theta = tableIITheta();
  const FootContact c =
      solveFootContact(shippedContour(), Side::Right, kFlat, kickDirection(theta), kHeight);
  ASSERT_TRUE(c.ok()) << c.message;
  EXPECT_NEAR(c.contactInSoleM.y() + kRightSoleYInRobot, -0.03613, 1e-4);  // y_R
  EXPECT_NEAR(c.contactInSoleM.x(), 0.09931, 1e-4);
  EXPECT_DOUBLE_EQ(c.contactInSoleM.z(), kHeight);
  EXPECT_TRUE(c.innerSide);
  EXPECT_NEAR(c.slope, -std::tan(theta), 1e-9);  // f′(y) = −tan θ
  EXPECT_LT((c.normalInRobot - kickDirection(theta)).norm(), 1e-9);
  EXPECT_LT(c.normalToKickRad, 1e-6);
}

TEST(FootContact, TheLiteralPlusTanThetaWouldBeTheOuterSide) {
  // f′(y) = +tan θ is what the right foot solves for a kick at −θ.
  const double theta = tableIITheta();
  const FootContact c =
      solveFootContact(shippedContour(), Side::Right, kFlat, kickDirection(-theta), kHeight);
  ASSERT_TRUE(c.ok()) << c.message;
  EXPECT_NEAR(c.contactInSoleM.y() + kRightSoleYInRobot, -0.0639, 2e-4);
  EXPECT_FALSE(c.innerSide);
  // That point's normal is 2θ ≈ 39° off the real K.
  EXPECT_NEAR(std::acos(c.normalInRobot.dot(kickDirection(theta))) / kDeg, 2.0 * theta / kDeg,
              1e-6);
}

TEST(FootContact, BothFeetBothSignsLeftMirrorsRight) {
  for (double deg = -45.0; deg <= 45.0; deg += 5.0) {
    const double theta = deg * kDeg;
    const FootContact right =
        solveFootContact(shippedContour(), Side::Right, kFlat, kickDirection(theta), kHeight);
    const FootContact left =
        solveFootContact(shippedContour(), Side::Left, kFlat, kickDirection(-theta), kHeight);
    ASSERT_TRUE(right.ok()) << deg << ": " << right.message;
    ASSERT_TRUE(left.ok()) << deg << ": " << left.message;
    EXPECT_NEAR(right.slope, -std::tan(theta), 1e-9) << deg;
    EXPECT_NEAR(left.slope, std::tan(theta), 1e-9) << deg;
    EXPECT_NEAR(left.contactInSoleM.x(), right.contactInSoleM.x(), 1e-12) << deg;
    EXPECT_NEAR(left.contactInSoleM.y(), -right.contactInSoleM.y(), 1e-12) << deg;
    EXPECT_EQ(left.innerSide, right.innerSide);
    // A kick toward the other foot's side uses the inner side; away from it, the outer.
    EXPECT_EQ(right.innerSide, theta >= 0.0) << deg;
    EXPECT_LT(std::abs(acrossK(right.normalInRobot, theta)), 1e-9);
    EXPECT_LT(std::abs(acrossK(left.normalInRobot, -theta)), 1e-9);
  }
}

TEST(FootContact, WhereTwoPointsMatchTheInnerSideIsTaken) {
  // x = 0.1 + 20·y³: the slope 60·y² matches 0.05 at y = ±0.0289, once on each side.
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i <= 28; ++i) {
    const double y = -0.035 + 0.0025 * i;
    points.emplace_back(0.1 + 20.0 * y * y * y, y);
  }
  const model::FootContourFit fit = model::fitFootContour(points, 3);
  ASSERT_TRUE(fit.ok()) << fit.message;
  const double theta = -std::atan(0.05);  // f′ = −tan θ = 0.05 on the right foot
  const FootContact right =
      solveFootContact(fit.contour, Side::Right, kFlat, kickDirection(theta), kHeight);
  ASSERT_TRUE(right.ok()) << right.message;
  EXPECT_TRUE(right.innerSide);
  EXPECT_NEAR(right.contactInSoleM.y(), std::sqrt(0.05 / 60.0), 1e-9);
  const FootContact left =
      solveFootContact(fit.contour, Side::Left, kFlat, kickDirection(-theta), kHeight);
  ASSERT_TRUE(left.ok()) << left.message;
  EXPECT_TRUE(left.innerSide);
  EXPECT_NEAR(left.contactInSoleM.y(), -std::sqrt(0.05 / 60.0), 1e-9);
}

TEST(FootContact, RolledFootSolvesTanThetaOverCosPhiAndReportsTheTilt) {
  const double theta = tableIITheta();
  for (double phi : {-0.3, -0.1, 0.15, 0.3}) {
    const FootContact c =
        solveFootContact(shippedContour(), Side::Right, rotX(phi), kickDirection(theta), kHeight);
    ASSERT_TRUE(c.ok()) << phi << ": " << c.message;
    EXPECT_NEAR(c.slope, -std::tan(theta) / std::cos(phi), 1e-9) << phi;
    EXPECT_LT(std::abs(acrossK(c.normalInRobot, theta)), 1e-9) << phi;
    EXPECT_GT(c.normalInRobot.dot(kickDirection(theta)), 0.0);
    // The normal leaves the horizontal by asin(|n_z|), n_z = −f′·sin φ/‖(1, f′)‖.
    const double nz = -c.slope * std::sin(phi) / std::hypot(1.0, c.slope);
    EXPECT_NEAR(c.normalInRobot.z(), nz, 1e-12);
    EXPECT_NEAR(c.normalToKickRad, std::asin(std::abs(nz)), 1e-9) << phi;
  }
}

TEST(FootContact, AnyOrientationMeetsTheAcrossKCondition) {
  const double theta = tableIITheta();
  for (const Eigen::Vector3d& rpy :
       {Eigen::Vector3d(0.15, -0.1, 0.2), Eigen::Vector3d(-0.2, 0.2, -0.1),
        Eigen::Vector3d(0.3, 0.0, 0.0), Eigen::Vector3d(0.0, 0.3, 0.0)}) {
    const FootContact c = solveFootContact(shippedContour(), Side::Right, rotationFromRpy(rpy),
                                           kickDirection(theta), kHeight);
    ASSERT_TRUE(c.ok()) << rpy.transpose() << ": " << c.message;
    EXPECT_LT(std::abs(acrossK(c.normalInRobot, theta)), 1e-9) << rpy.transpose();
    EXPECT_LT((rotationFromRpy(rpy) * c.normalInSole - c.normalInRobot).norm(), 1e-15);
  }
  // A yawed flat foot sees the kick at θ − ψ.
  const double psi = 0.1;
  const FootContact yawed =
      solveFootContact(shippedContour(), Side::Right, rotZ(psi), kickDirection(theta), kHeight);
  ASSERT_TRUE(yawed.ok());
  EXPECT_NEAR(yawed.slope, -std::tan(theta - psi), 1e-9);
  EXPECT_LT(yawed.normalToKickRad, 1e-6);
}

TEST(FootContact, UnreachableAnglesGiveAReasonNotNaN) {
  // The contour's slope spans about ±1.98: beyond θ ≈ 63° nothing faces along K.
  for (double deg : {70.0, -70.0, 120.0, 180.0}) {
    const FootContact c =
        solveFootContact(shippedContour(), Side::Right, kFlat, kickDirection(deg * kDeg), kHeight);
    EXPECT_FALSE(c.ok()) << deg;
    EXPECT_EQ(c.reason, ContactReason::NoMatchInRange) << deg;
    EXPECT_NE(c.message.find("slope"), std::string::npos) << c.message;
    EXPECT_TRUE(c.contactInSoleM.allFinite());
    EXPECT_TRUE(c.normalInRobot.allFinite());
    EXPECT_TRUE(std::isfinite(c.normalToKickRad));
  }
  // Just inside the range still works.
  EXPECT_TRUE(
      solveFootContact(shippedContour(), Side::Right, kFlat, kickDirection(60.0 * kDeg), kHeight)
          .ok());
}

TEST(FootContact, InvalidInputsAreRefused) {
  const FootContact up =
      solveFootContact(shippedContour(), Side::Right, kFlat, Eigen::Vector3d::UnitZ(), kHeight);
  EXPECT_EQ(up.reason, ContactReason::InvalidInput);
  Eigen::Matrix3d notRotation = Eigen::Matrix3d::Identity();
  notRotation(0, 0) = 2.0;
  EXPECT_EQ(solveFootContact(shippedContour(), Side::Right, notRotation, Eigen::Vector3d::UnitX(),
                             kHeight)
                .reason,
            ContactReason::InvalidInput);
  const Eigen::Vector3d nanK(std::nan(""), 0.0, 0.0);
  EXPECT_EQ(solveFootContact(shippedContour(), Side::Right, kFlat, nanK, kHeight).reason,
            ContactReason::InvalidInput);
  EXPECT_EQ(reasonName(ContactReason::NoMatchInRange), "no-match-in-range");
}

}  // namespace
}  // namespace naokick::kick

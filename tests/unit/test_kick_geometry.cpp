#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "naokick/kick/kick_geometry.hpp"
#include "naokick/model/rotation.hpp"

namespace naokick::kick {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
const Eigen::Vector3d kTableIIBall(0.15, -0.05, 0.0325);
const Eigen::Vector3d kTableIITarget(2.0, 0.6, 0.0325);

TEST(KickGeometry, TableIIGivesThetaLegAndBallContact) {
  const double theta = kickAngleRad(kTableIIBall, kTableIITarget);
  EXPECT_NEAR(theta / kDeg, 19.359, 0.01);
  EXPECT_EQ(kickingLeg(kTableIIBall), Side::Right);
  const Eigen::Vector3d pBc = ballContactPoint(kTableIIBall, theta, 0.0325);
  EXPECT_NEAR(pBc.x(), 0.11934, 1e-5);
  EXPECT_NEAR(pBc.y(), -0.06077, 1e-5);
  EXPECT_NEAR(pBc.z(), 0.0325, 1e-12);
}

TEST(KickGeometry, ThetaIsThePapersFiveAndKeepsItsQuadrant) {
  const double theta = kickAngleRad(kTableIIBall, kTableIITarget);
  EXPECT_NEAR(theta, std::atan((0.6 - -0.05) / (2.0 - 0.15)), 1e-15);
  // Behind and to the left: atan of the ratio alone would point forward.
  EXPECT_NEAR(kickAngleRad({0.2, 0.0, 0.0}, {0.0, 0.2, 0.0}), 135.0 * kDeg, 1e-12);
  EXPECT_NEAR(kickAngleRad({0.2, 0.0, 0.0}, {0.2, -1.0, 0.0}), -90.0 * kDeg, 1e-12);
}

TEST(KickGeometry, BallFrameIsRzAndKIsItsXAxis) {
  for (double theta : {-1.0, -0.3, 0.0, 0.4, 2.5}) {
    const Eigen::Matrix3d rB = ballFrameRotation(theta);
    EXPECT_LT((rB - model::rotZ(theta)).norm(), 1e-15);
    EXPECT_LT((rB.col(0) - kickDirection(theta)).norm(), 1e-15);
    EXPECT_NEAR(kickDirection(theta).norm(), 1.0, 1e-15);
    const Eigen::Vector3d ball(0.1, 0.02, 0.0325);
    // (7): the contact point is r_B behind the centre along K.
    EXPECT_LT(
        (ballContactPoint(ball, theta, 0.0325) - (ball - 0.0325 * kickDirection(theta))).norm(),
        1e-15);
  }
}

TEST(KickGeometry, LegRuleRightBelowZeroLeftOtherwise) {
  EXPECT_EQ(kickingLeg({0.15, -0.001, 0.0325}), Side::Right);
  EXPECT_EQ(kickingLeg({0.15, -0.05, 0.0325}), Side::Right);
  EXPECT_EQ(kickingLeg({0.15, 0.0, 0.0325}), Side::Left);  // p_Boy ≥ 0 → left
  EXPECT_EQ(kickingLeg({0.15, 0.03, 0.0325}), Side::Left);
}

TEST(KickGeometry, RightLegAimsAtTheGoalsLeftSideInsetAndMirrored) {
  GoalPostsInRobot goal{{3.0, -0.75}, {3.0, 0.75}};  // 1.5 m wide
  const Eigen::Vector3d right = goalTarget(goal, Side::Right, 0.25);
  EXPECT_NEAR(right.x(), 3.0, 1e-15);
  EXPECT_NEAR(right.y(), 0.75 - 0.375, 1e-15);
  const Eigen::Vector3d left = goalTarget(goal, Side::Left, 0.25);
  EXPECT_NEAR(left.y(), -0.75 + 0.375, 1e-15);
  // The posts' order does not matter: the left side is the larger y.
  std::swap(goal.postAM, goal.postBM);
  EXPECT_LT((goalTarget(goal, Side::Right, 0.25) - right).norm(), 1e-15);
  EXPECT_NEAR(goalTarget(goal, Side::Right, 0.0).y(), 0.75, 1e-15);  // on the post
  EXPECT_NEAR(goalTarget(goal, Side::Left, 0.5).y(), 0.0, 1e-15);    // the centre
  // A goal seen at an angle: the inset runs along the goal line.
  const GoalPostsInRobot skew{{2.0, 1.0}, {3.0, -0.5}};
  const Eigen::Vector3d t = goalTarget(skew, Side::Right, 0.25);
  EXPECT_NEAR(t.x(), 2.25, 1e-15);
  EXPECT_NEAR(t.y(), 0.625, 1e-15);
}

}  // namespace
}  // namespace naokick::kick

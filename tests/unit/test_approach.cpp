// The approach's geometry (app/naokick/src/approach.cpp): the stance, the legs it is walked in,
// and {R}'s move from the torso's.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "naokick/app/approach.hpp"

namespace naokick::app {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

kick::KickRequest request(double bx, double by, double tx, double ty) {
  kick::KickRequest r;
  r.ballInRobotM = {bx, by, 0.0325};
  r.targetInRobotM = {tx, ty, 0.0};
  return r;
}

/// The ball seen from `pose` (a pose in {R}).
Eigen::Vector2d seenFrom(const walk::GroundPose& pose, const Eigen::Vector3d& p) {
  return Eigen::Rotation2Dd(-pose.yaw) * (p.head<2>() - Eigen::Vector2d(pose.x, pose.y));
}

TEST(Approach, TheStanceFacesTheTargetWithTheBallOnTheRightLegsSpot) {
  const kick::KickRequest r = request(0.8, 0.6, 3.0, 1.6);
  const walk::GroundPose s = stanceFor(r, 0.0);
  EXPECT_NEAR(s.yaw, std::atan2(1.0, 2.2), 1e-12);
  const Eigen::Vector2d ball = seenFrom(s, r.ballInRobotM);
  EXPECT_NEAR(ball.x(), 0.15, 1e-12);
  EXPECT_NEAR(ball.y(), -0.05, 1e-12);
  const Eigen::Vector2d target = seenFrom(s, r.targetInRobotM);
  EXPECT_NEAR(target.y(), -0.05, 1e-12) << "the target straight ahead of the ball";
  EXPECT_NEAR(seenFrom(stanceFor(r, 0.05), r.ballInRobotM).x(), 0.20, 1e-12);
}

TEST(Approach, AFarBallIsWalkedToInLegsAndANearOneKicked) {
  // Off to the side: turn toward the stance first.
  const ApproachLeg turn = nextLeg(request(0.6, 0.6, 3.0, 1.6));
  ASSERT_EQ(turn.kind, ApproachLeg::Kind::Walk);
  EXPECT_EQ(turn.walkTo.x, 0.0);
  EXPECT_GT(turn.walkTo.yaw, 30 * kDeg);
  // Ahead: walk to 5 cm short of the stance, heading kept.
  const ApproachLeg ahead = nextLeg(request(0.8, -0.05, 3.0, -0.05));
  ASSERT_EQ(ahead.kind, ApproachLeg::Kind::Walk);
  EXPECT_NEAR(ahead.walkTo.x, 0.8 - 0.20, 1e-12);
  EXPECT_NEAR(ahead.walkTo.yaw, 0.0, 1e-12);
  // Near, facing the target: the rest of the way, whole.
  const ApproachLeg rest = nextLeg(request(0.19, -0.05, 3.0, -0.05));
  ASSERT_EQ(rest.kind, ApproachLeg::Kind::Walk);
  EXPECT_NEAR(rest.walkTo.x, 0.04, 1e-12);
  // On the spot, the target straight ahead: kick.
  EXPECT_EQ(nextLeg(request(0.16, -0.045, 3.0, -0.05)).kind, ApproachLeg::Kind::Kick);
  // On the spot, the target 20° off: turn first.
  const ApproachLeg face = nextLeg(request(0.15, -0.05, 2.0, 0.7));
  ASSERT_EQ(face.kind, ApproachLeg::Kind::Walk);
  EXPECT_GT(face.walkTo.yaw, 15 * kDeg);
}

TEST(Approach, RMovesAsTheTorsoDoesSeenFromOverTheSoles) {
  const walk::GroundPose torsoInR{0.03, 0.0, 0.0};
  // A pure move forward: {R} moves the same.
  const walk::GroundPose f = frameMoved({0.5, 0.0, 0.0}, torsoInR);
  EXPECT_NEAR(f.x, 0.5, 1e-12);
  EXPECT_NEAR(f.y, 0.0, 1e-12);
  // A turn on the spot about the torso: {R}, 3 cm behind it, swings around it.
  const walk::GroundPose t = frameMoved({0.0, 0.0, std::numbers::pi / 2}, torsoInR);
  EXPECT_NEAR(t.x, 0.03, 1e-12);
  EXPECT_NEAR(t.y, -0.03, 1e-12);
  EXPECT_NEAR(t.yaw, std::numbers::pi / 2, 1e-12);
}

}  // namespace
}  // namespace naokick::app

// A walk carried on from one of its step boundaries (walk::planWalkOn): the new trajectory joins
// the old on that tick's pose, a continuation at the same velocity retraces the old walk, and a
// change of velocity keeps inside the acceleration limits and the joints' speeds.

#include <gtest/gtest.h>

#include <cmath>

#include "naokick/walk/velocity_changes.hpp"
#include "naokick/walk/walk_plan.hpp"
#include "walk_fixture.hpp"

namespace naokick::walk {
namespace {

using test::fixture;
using test::soleGapM;

WalkPlan forward(double forS) {
  return planWalk(fixture().body(), fixture().walk, velocityRequest(0.1, 0.0, 0.0, forS));
}

double largestJointGap(const model::JointAngles& a, const model::JointAngles& b) {
  double gap = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) gap = std::max(gap, std::abs(a[i] - b[i]));
  return gap;
}

TEST(WalkContinuation, EveryStepHasABoundaryWhoseStateIsThePlans) {
  const WalkPlan p = forward(4.0);
  ASSERT_TRUE(p.accepted) << p.message;
  ASSERT_EQ(p.boundaries.size(), p.footsteps.steps.size());
  for (std::size_t i = 0; i < p.boundaries.size(); ++i) {
    const WalkBoundary& b = p.boundaries[i];
    if (i > 0) {
      EXPECT_GT(b.tick, p.boundaries[i - 1].tick);
    }
    EXPECT_EQ(largestJointGap(b.q, (*p.trajectory)[b.tick]), 0.0) << i;
    // The swing foot of the step after it stands where that step lifts it from.
    const Footstep& next = p.footsteps.steps[i];
    const GroundPose& foot = b.steps.feet[model::sideIndex(next.swing)];
    EXPECT_NEAR(foot.x, next.from.x, 1e-12) << i;
    EXPECT_EQ(model::otherSide(b.steps.lastSwing), next.swing) << i;
  }
}

TEST(WalkContinuation, AtTheSameVelocityItRetracesTheWalkFromTheBoundary) {
  const WalkConfig& c = fixture().walk;
  const WalkPlan p = forward(6.0);
  ASSERT_TRUE(p.accepted) << p.message;
  const std::size_t k = 10;  // past the ramp up, before the ramp down
  const WalkBoundary& b = p.boundaries[k];
  const double velocitySteps = std::round(6.0 / c.stepS);
  const double restS = (velocitySteps - static_cast<double>(k)) * c.stepS;
  const WalkPlan on = planWalkOn(fixture().body(), c, b, velocityRequest(0.1, 0.0, 0.0, restS));
  ASSERT_TRUE(on.accepted) << on.message;
  ASSERT_EQ(on.trajectory->size(), p.trajectory->size() - b.tick);
  double gap = 0.0;
  for (std::size_t i = 0; i < on.trajectory->size(); ++i)
    gap = std::max(gap, largestJointGap((*on.trajectory)[i], (*p.trajectory)[b.tick + i]));
  EXPECT_LT(gap, 1e-9);
  EXPECT_NEAR(on.odometry().x, p.odometry().x, 1e-9);
  EXPECT_EQ(on.trajectory->support(0), p.trajectory->support(b.tick));
}

TEST(WalkContinuation, AChangeOfVelocityJoinsOnThePoseAndKeepsInsideTheLimits) {
  const WalkConfig& c = fixture().walk;
  const WalkPlan p = forward(6.0);
  ASSERT_TRUE(p.accepted) << p.message;
  const WalkBoundary& b = p.boundaries[8];
  const WalkPlan on = planWalkOn(fixture().body(), c, b, velocityRequest(-0.05, 0.04, -0.3, 4.0));
  ASSERT_TRUE(on.accepted) << on.message;
  EXPECT_EQ(largestJointGap(on.trajectory->front(), b.q), 0.0);
  EXPECT_LE(on.diagnostics.maxSpeedRatio, 1.0);  // the join included
  EXPECT_LT(largestJointGap(on.trajectory->back(), fixture().motion.stand.postureRad), 1e-12);
  // The velocity moves step by step by no more than the acceleration allows.
  Eigen::Vector3d last = b.steps.velocity;
  for (const Footstep& s : on.footsteps.steps) {
    if (s.velocity.isZero()) continue;  // the closing steps
    EXPECT_LE(std::abs(s.velocity.x() - last.x()), c.accelerationMps2 * c.stepS + 1e-9);
    EXPECT_LE(std::abs(s.velocity.z() - last.z()), c.turnAccelerationRadPerS2 * c.stepS + 1e-9);
    last = s.velocity;
  }
  // It turned clockwise and went back from where the first walk had got to.
  EXPECT_LT(on.odometry().yaw, -0.5);
  EXPECT_LT(on.odometry().x, b.steps.frame.x + 0.05);
}

TEST(WalkContinuation, TheFeetNeverCrossThroughSeededChangesOfVelocity) {
  const WalkConfig& c = fixture().walk;
  const std::array<GroundPose, 2> stand = {GroundPose{0, 0.05, 0}, GroundPose{0, -0.05, 0}};
  const auto changes = randomVelocityChanges(3, 400.0, c);
  double worst = INFINITY;
  for (std::size_t i = 1; i < changes.size(); ++i) {
    const VelocityChange& a = changes[i - 1];
    const VelocityChange& b = changes[i];
    const FootstepPlan first =
        planFootsteps(velocityRequest(a.vxMps, a.vyMps, a.omegaRadPerS, 4.0), c, stand);
    const Footstep& at = first.steps[8];
    StepState from{{}, first.steps[7].frame, first.steps[7].swing, first.steps[7].velocity};
    from.feet[model::sideIndex(at.swing)] = at.from;
    from.feet[model::sideIndex(model::otherSide(at.swing))] = at.support;
    const FootstepPlan on =
        continueFootsteps(velocityRequest(b.vxMps, b.vyMps, b.omegaRadPerS, 4.0), c, stand, from);
    for (const Footstep& s : on.steps) worst = std::min(worst, soleGapM(s.support, s.to, s.swing));
  }
  EXPECT_GT(worst, 0.01) << "the soles came within 10 mm of each other";
}

TEST(WalkContinuation, AWalkToOrAVelocityPastTheLimitsIsRefusedByName) {
  const WalkPlan p = forward(4.0);
  ASSERT_TRUE(p.accepted) << p.message;
  const WalkBoundary& b = p.boundaries[4];
  const WalkPlan to = planWalkOn(fixture().body(), fixture().walk, b, walkToRequest({1, 0, 0}));
  EXPECT_FALSE(to.accepted);
  EXPECT_NE(to.message.find("walk-to does not continue"), std::string::npos) << to.message;
  const WalkPlan fast =
      planWalkOn(fixture().body(), fixture().walk, b, velocityRequest(0.5, 0, 0, 2.0));
  EXPECT_FALSE(fast.accepted);
  EXPECT_NE(fast.message.find("forward_mps"), std::string::npos) << fast.message;
}

TEST(VelocityChanges, SeededChangesEvery2To5sInsideTheirShareOfTheLimits) {
  const WalkConfig& c = fixture().walk;
  const auto a = randomVelocityChanges(7, 600.0, c);
  const auto b = randomVelocityChanges(7, 600.0, c);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GT(a.size(), 120u);
  ASSERT_LT(a.size(), 301u);
  EXPECT_EQ(a.front().atS, 0.0);
  bool backward = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].vxMps, b[i].vxMps);
    if (i > 0) {
      EXPECT_GE(a[i].atS - a[i - 1].atS, 2.0);
      EXPECT_LE(a[i].atS - a[i - 1].atS, 5.0);
    }
    const double vx = a[i].vxMps / (a[i].vxMps >= 0 ? c.forwardMps : c.backwardMps);
    const double n = std::hypot(vx, a[i].vyMps / c.sidewaysMps, a[i].omegaRadPerS / c.turnRadPerS);
    EXPECT_LE(n, 0.8 + 1e-12);
    backward = backward || a[i].vxMps < 0.0;
  }
  EXPECT_TRUE(backward);
  EXPECT_NE(randomVelocityChanges(8, 600.0, c).front().vxMps, a.front().vxMps);
}

}  // namespace
}  // namespace naokick::walk

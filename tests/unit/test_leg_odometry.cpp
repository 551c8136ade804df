// The walk's odometry from measured frames: the planned walk's joints fed back as if measured,
// with the FSRs loaded as its support schedule says, must add up to the planned odometry; the
// heading follows the gyro; a robot in the air keeps its support.

#include <gtest/gtest.h>

#include <cmath>

#include "naokick/lola/cycle.hpp"
#include "naokick/model/forward_kinematics.hpp"
#include "naokick/walk/leg_odometry.hpp"
#include "naokick/walk/walk_plan.hpp"
#include "walk_fixture.hpp"

namespace naokick::walk {
namespace {

using test::fixture;

constexpr float kBodyKg = 5.3F;

/// A frame measuring `q`, the weight on the soles `support` names (split on both).
lola::SensorFrame measured(const model::JointAngles& q, model::Support support) {
  lola::SensorFrame s;
  for (std::size_t i = 0; i < q.size(); ++i) s.position[i] = static_cast<float>(q[i]);
  const float left = support == model::Support::Left    ? kBodyKg
                     : support == model::Support::Right ? 0.0F
                                                        : kBodyKg / 2;
  for (std::size_t i = 0; i < 4; ++i) {
    s.fsr[i] = left / 4;
    s.fsr[4 + i] = (kBodyKg - left) / 4;
  }
  return s;
}

/// Plays the planned walk through the odometry.
OdometryEstimate odometryOf(const WalkPlan& plan) {
  LegOdometry odometry(fixture().robot.model);
  const model::JointTrajectory& t = *plan.trajectory;
  for (std::size_t i = 0; i < t.size(); ++i) {
    odometry.update(measured(t[i], t.support(i)), lola::kCycleS);
  }
  return odometry.estimate();
}

TEST(LegOdometry, ThePlannedWalksJointsAddUpToItsPlannedOdometry) {
  for (const WalkRequest& r :
       {velocityRequest(0.15, 0.0, 0.0, 4.0), velocityRequest(-0.1, 0.0, 0.0, 3.0),
        velocityRequest(0.0, 0.08, 0.0, 3.0)}) {
    const WalkPlan plan = planWalk(fixture().body(), fixture().walk, r);
    ASSERT_TRUE(plan.accepted) << plan.message;
    const OdometryEstimate e = odometryOf(plan);
    const GroundPose planned = plan.odometry();
    EXPECT_GT(e.supportChanges, plan.footsteps.steps.size() / 2) << "the support passed";
    EXPECT_NEAR(e.torso.x, planned.x, 0.005) << r.vxMps << "," << r.vyMps;
    EXPECT_NEAR(e.torso.y, planned.y, 0.005) << r.vxMps << "," << r.vyMps;
    EXPECT_NEAR(e.legsYawRad, planned.yaw, 0.01);
    EXPECT_GE(e.pathM, std::hypot(planned.x, planned.y) - 0.005);
  }
}

TEST(LegOdometry, TheHeadingFollowsTheGyroAndTheLegsHeadingTheJoints) {
  const model::JointAngles& stand = fixture().motion.stand.postureRad;
  LegOdometry odometry(fixture().robot.model);
  lola::SensorFrame s = measured(stand, model::Support::Both);
  s.gyroscope = {0.0F, 0.0F, 0.5F};  // a sole spinning on the carpet, the joints still
  for (int i = 0; i <= 100; ++i) odometry.update(s, 0.01);
  EXPECT_NEAR(odometry.estimate().torso.yaw, 0.5, 1e-6);
  EXPECT_NEAR(odometry.estimate().legsYawRad, 0.0, 1e-9);
  // The torso swings about the support sole (the left one, at the start) and keeps its distance.
  const GroundPose sole = groundPoseOf(model::soleInTorso(
      fixture().robot.model, model::Side::Left, model::legAngles(stand, model::Side::Left)));
  const double r = std::hypot(sole.x, sole.y);
  const GroundPose& torso = odometry.estimate().torso;
  EXPECT_NEAR(std::hypot(torso.x, torso.y), 2.0 * r * std::sin(0.5 / 2), 1e-6);
  EXPECT_EQ(odometry.estimate().supportChanges, 0u) << "an even load keeps the support";
}

TEST(LegOdometry, ARobotInTheAirKeepsItsSupport) {
  const model::JointAngles& stand = fixture().motion.stand.postureRad;
  LegOdometry odometry(fixture().robot.model);
  lola::SensorFrame s = measured(stand, model::Support::Right);
  for (float& f : s.fsr) f *= 0.1F;  // 0.53 kg in all: below kMinLoadKg
  odometry.update(s, lola::kCycleS);
  odometry.update(s, lola::kCycleS);
  EXPECT_EQ(odometry.estimate().support, model::Side::Left);
  EXPECT_EQ(odometry.estimate().supportChanges, 0u);
}

}  // namespace
}  // namespace naokick::walk

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "motion_fixture.hpp"
#include "naokick/motion/safety_filter.hpp"

namespace naokick::motion {
namespace {

using lola::Joint;

class SafetyFilterTest : public ::testing::Test {
 protected:
  const MotionConfig& cfg = test::realConfig();
  SafetyFilter filter{test::realRobot().limits, cfg.safety};
  lola::ActuatorFrame cmd;
};

TEST_F(SafetyFilterTest, ClampsToLimitsAndNeverStepsFasterThanTheJoint) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> wild(-10.0F, 10.0F);
  lola::JointArray<float> prev = filter.lastPosition();
  for (int n = 0; n < 5000; ++n) {
    for (auto& q : cmd.position) q = wild(rng);
    for (auto& s : cmd.stiffness) s = wild(rng);
    filter.apply(cmd);
    for (std::size_t i = 0; i < lola::kJointCount; ++i) {
      // Exactly inside, also after the double → float rounding of the limit.
      ASSERT_TRUE(test::realRobot().limits[i].contains(cmd.position[i]))
          << lola::kJointNames[i] << " = " << cmd.position[i];
      const double step = std::abs(cmd.position[i] - prev[i]);
      ASSERT_LE(step, test::realRobot().limits[i].maxStepRad(cfg.safety.speedFraction) + 1e-6);
      ASSERT_GE(cmd.stiffness[i], 0.0F);
      ASSERT_LE(cmd.stiffness[i], 1.0F);
    }
    prev = cmd.position;
  }
  EXPECT_GT(filter.counters().clamped, 0U);
  EXPECT_GT(filter.counters().rateLimited, 0U);
}

TEST_F(SafetyFilterTest, NaNAndInfAreReplacedByTheLastSafeCommand) {
  lola::JointArray<float> here;
  here.fill(0.0F);
  here[Joint::LKneePitch] = 0.5F;
  filter.reset(here, here);
  cmd.position = here;
  cmd.position[Joint::LKneePitch] = std::numeric_limits<float>::quiet_NaN();
  cmd.position[Joint::HeadYaw] = std::numeric_limits<float>::infinity();
  cmd.stiffness = here;
  cmd.stiffness[Joint::LKneePitch] = std::numeric_limits<float>::quiet_NaN();
  filter.apply(cmd);
  EXPECT_FLOAT_EQ(cmd.position[Joint::LKneePitch], 0.5F);
  EXPECT_FLOAT_EQ(cmd.position[Joint::HeadYaw], 0.0F);
  EXPECT_FLOAT_EQ(cmd.stiffness[Joint::LKneePitch], 0.5F);
  EXPECT_EQ(filter.counters().nonFinite, 3U);
}

TEST_F(SafetyFilterTest, ResetMakesTheMeasuredPoseTheStartingPoint) {
  lola::JointArray<float> measured;
  measured[Joint::RKneePitch] = 2.0F;
  filter.reset(measured, {});
  cmd.position = measured;
  cmd.position[Joint::RKneePitch] = 0.0F;  // far away: only one step is allowed
  filter.apply(cmd);
  const float step = filter.maxStep()[Joint::RKneePitch];
  EXPECT_NEAR(cmd.position[Joint::RKneePitch], 2.0F - step, 1e-6);
}

TEST_F(SafetyFilterTest, StiffnessCannotJump) {
  filter.reset({}, {});
  cmd.stiffness.fill(1.0F);
  filter.apply(cmd);
  EXPECT_NEAR(cmd.stiffness[Joint::LHipPitch], cfg.safety.stiffnessRatePerS * kCycleS, 1e-6);
}

}  // namespace
}  // namespace naokick::motion

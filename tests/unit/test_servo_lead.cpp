// The kick commanded ahead of its plan (servo_lead.hpp): a moving joint ahead by lead × its
// speed, a joint at rest where the plan has it, the ends the plan's own, and the commands inside
// the joints' limits and speeds.

#include <gtest/gtest.h>

#include <vector>

#include "motion_fixture.hpp"
#include "naokick/kick/servo_lead.hpp"
#include "naokick/lola/cycle.hpp"

namespace naokick::kick {
namespace {

using lola::Joint;
using model::JointAngles;

const model::JointLimits& limits() { return test::realRobot().limits; }

/// From the stand, RHipPitch turns at `speed` rad/s (negative: forward) for `moving` ticks
/// between `still` ticks at rest on either side; LKneePitch never moves.
std::vector<JointAngles> ramp(double speed, std::size_t still, std::size_t moving) {
  JointAngles q = test::realConfig().stand.postureRad;
  q[Joint::LKneePitch] = 0.5;
  std::vector<JointAngles> out(still, q);
  for (std::size_t i = 0; i < moving; ++i) {
    q[Joint::RHipPitch] += speed * lola::kCycleS;
    out.push_back(q);
  }
  out.insert(out.end(), still, q);
  return out;
}

TEST(ServoLead, AMovingJointIsCommandedAheadByTheLeadTimesItsSpeed) {
  // 2 rad/s: the step onto the ramp (its sudden start) stays under the joint's 5.8 rad/s.
  const std::vector<JointAngles> plan = ramp(-2.0, 3, 10);
  const LedPoses led = leadForServos(plan, limits(), 0.9, 0.024);
  const std::size_t mid = 8;
  EXPECT_NEAR(led.commands[mid][Joint::RHipPitch], plan[mid][Joint::RHipPitch] - 0.024 * 2.0,
              1e-12);
  EXPECT_DOUBLE_EQ(led.commands[mid][Joint::LKneePitch], 0.5);
  EXPECT_EQ(led.speedCutTicks, 0U);
}

TEST(ServoLead, AJointAtRestAndTheEndsAreWhereThePlanHasThem) {
  const std::vector<JointAngles> plan = ramp(-3.0, 3, 10);
  const LedPoses led = leadForServos(plan, limits(), 0.9, 0.024);
  ASSERT_EQ(led.commands.size(), plan.size());
  for (const std::size_t i : {std::size_t{0}, std::size_t{1}, plan.size() - 2, plan.size() - 1}) {
    for (std::size_t j = 0; j < lola::kJointCount; ++j) {
      EXPECT_DOUBLE_EQ(led.commands[i][j], plan[i][j]) << i << " " << lola::kJointNames[j];
    }
  }
  // Moving from its first pose: the first command is still the plan's.
  const LedPoses fromRest = leadForServos(ramp(-3.0, 0, 5), limits(), 0.9, 0.024);
  EXPECT_DOUBLE_EQ(fromRest.commands[0][Joint::RHipPitch], ramp(-3.0, 0, 5)[0][Joint::RHipPitch]);
}

TEST(ServoLead, TheCommandsStayInsideTheJointsSpeedAndLimits) {
  // Starting at full allowed speed: the lead's jump ahead would outrun the joint; it is cut, and
  // the command catches up as the plan stops.
  const double fraction = 0.9;
  const double full = -fraction * limits()[Joint::RHipPitch].speedRadPerS;
  const std::vector<JointAngles> plan = ramp(full, 3, 10);
  const LedPoses led = leadForServos(plan, limits(), fraction, 0.024);
  EXPECT_GT(led.speedCutTicks, 0U);
  for (std::size_t i = 1; i < plan.size(); ++i) {
    for (std::size_t j = 0; j < lola::kJointCount; ++j) {
      EXPECT_LE(std::abs(led.commands[i][j] - led.commands[i - 1][j]),
                limits()[j].maxStepRad(fraction) + 1e-12)
          << i << " " << lola::kJointNames[j];
    }
  }
  EXPECT_DOUBLE_EQ(led.commands.back()[Joint::RHipPitch], plan.back()[Joint::RHipPitch]);
  // Toward a limit: never past it.
  std::vector<JointAngles> toLimit = ramp(-3.0, 3, 10);
  const double lo = limits()[Joint::RHipPitch].minRad;
  for (auto& q : toLimit) q[Joint::RHipPitch] += lo + 0.01 - toLimit.back()[Joint::RHipPitch];
  for (const JointAngles& q : leadForServos(toLimit, limits(), fraction, 0.024).commands) {
    EXPECT_GE(q[Joint::RHipPitch], lo);
  }
}

TEST(ServoLead, NoLeadCommandsThePlanExactly) {
  const std::vector<JointAngles> plan = ramp(-3.0, 3, 10);
  const LedPoses led = leadForServos(plan, limits(), 0.9, 0.0);
  for (std::size_t i = 0; i < plan.size(); ++i) {
    for (std::size_t j = 0; j < lola::kJointCount; ++j) EXPECT_EQ(led.commands[i][j], plan[i][j]);
  }
}

}  // namespace
}  // namespace naokick::kick

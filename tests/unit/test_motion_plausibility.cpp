// Issue 19: what the module does with sensor frames the body cannot have sent, with motions that
// cannot end, and with the robot's own limits (hot joints, an empty battery, a fall).

#include <gtest/gtest.h>

#include <cmath>

#include "motion_fixture.hpp"
#include "naokick/motion/motion_module.hpp"

namespace naokick::motion {
namespace {

using lola::Joint;
using test::realConfig;
using test::realRobot;

/// A perfect body: measured = commanded, one frame late.
struct Body {
  lola::SensorFrame frame = test::sittingFrame();
  void follow(const lola::ActuatorFrame& cmd) {
    for (std::size_t i = 0; i < lola::kJointCount; ++i) {
      if (cmd.stiffness[i] > 0.0F) frame.position[i] = cmd.position[i];
      frame.stiffness[i] = cmd.stiffness[i];
    }
  }
};

/// Issue 19, defect 1: one corrupt but finite reading (LHipPitch = 1e6 rad) in the frame the
/// stand-up starts from, every later frame normal. Before the fix the stand-up was planned from
/// it (≈ 90 h long), the robot stayed stiff in standing-up, and the sit-down after SIGINT never
/// ended.
TEST(MotionPlausibility, OneCorruptJointReadingAtTheStandUpNeitherHangsNorStiffensTheRobot) {
  const auto& cfg = realConfig();
  MotionModule m(realRobot(), cfg);
  Body body;
  lola::SensorFrame corrupt = body.frame;
  corrupt.position[Joint::LHipPitch] = 1e6F;
  body.follow(m.tick(corrupt, {.stand = true, .stop = false}));
  for (float s : m.lastCommand().stiffness) EXPECT_EQ(s, 0.0F) << "nothing stiffens on it";
  int n = 0;
  for (; n < 2000 && m.state() != State::Standing; ++n)
    body.follow(m.tick(body.frame, {.stand = true, .stop = false}));
  ASSERT_EQ(m.state(), State::Standing) << stateName(m.state()) << " after " << n << " ticks";
  EXPECT_LT(n, 1000) << "a stand-up of seconds";
  for (std::size_t i = 0; i < lola::kJointCount; ++i)
    EXPECT_NEAR(body.frame.position[i], cfg.stand.postureRad[i], 1e-4) << lola::kJointNames[i];
  EXPECT_EQ(m.stats().implausibleFrames, 1U);
  EXPECT_EQ(m.stats().lastImplausible.field, ImplausibleField::Position);
  EXPECT_EQ(m.stats().lastImplausible.joint, static_cast<int>(Joint::LHipPitch));
  EXPECT_FLOAT_EQ(m.stats().lastImplausible.value, 1e6F);

  // SIGINT: the sit-down ends in seconds, limp.
  for (n = 0; n < 2000 && !m.finished(); ++n)
    body.follow(m.tick(body.frame, {.stand = true, .stop = true}));
  EXPECT_TRUE(m.finished()) << stateName(m.state()) << " after " << n << " ticks";
  for (float s : m.lastCommand().stiffness) EXPECT_EQ(s, 0.0F);
}

}  // namespace
}  // namespace naokick::motion

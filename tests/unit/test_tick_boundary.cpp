// The tick's error boundary (app::guardedTick): a tick that throws becomes a named fault and the
// module's safe fallback — hold, then sit down — never a dead process with stiff joints.

#include <gtest/gtest.h>

#include <stdexcept>

#include "motion_fixture.hpp"
#include "naokick/app/run_loop.hpp"

namespace naokick::app {
namespace {

using motion::MotionModule;
using motion::State;

/// Measured = commanded, as a perfect body answers.
void follow(lola::SensorFrame& frame, const lola::ActuatorFrame& cmd) {
  for (std::size_t i = 0; i < lola::kJointCount; ++i) {
    if (cmd.stiffness[i] > 0.0F) frame.position[i] = cmd.position[i];
    frame.stiffness[i] = cmd.stiffness[i];
  }
}

TEST(TickBoundary, ATickThatThrowsIsAFaultAnsweredWithTheHeldCommand) {
  MotionModule m(test::realRobot(), test::realConfig());
  lola::SensorFrame frame = test::sittingFrame();
  const motion::Requests stand{.stand = true, .stop = false};
  for (int n = 0; n < 2000 && m.state() != State::Standing; ++n)
    follow(frame, m.tick(frame, stand));
  ASSERT_EQ(m.state(), State::Standing);
  const lola::ActuatorFrame before = m.lastCommand();
  LoopReport report;
  const lola::ActuatorFrame& cmd = guardedTick(m, report, []() -> const lola::ActuatorFrame& {
    throw std::runtime_error("a bug in a motion");
  });
  EXPECT_EQ(report.tickExceptions, 1U);
  EXPECT_EQ(m.fault(), motion::Fault::TickThrew);
  EXPECT_EQ(m.state(), State::Holding);
  EXPECT_EQ(cmd.position, before.position) << "the last safe command, held";
  EXPECT_EQ(cmd.stiffness, before.stiffness);
  // The boundary keeps answering through the hold and the sit-down to the end.
  int n = 0;
  for (; n < 3000 && !m.finished(); ++n) {
    follow(frame, guardedTick(m, report, [&]() -> const lola::ActuatorFrame& {
             return m.tick(frame, stand);
           }));
  }
  EXPECT_TRUE(m.finished());
  for (float s : m.lastCommand().stiffness) EXPECT_EQ(s, 0.0F);
  EXPECT_EQ(report.tickExceptions, 1U);
}

/// Should the module's own fallback throw as well, the last safe pose is held and its stiffness
/// let down at the safety filter's rate until the module is done.
TEST(TickBoundary, WhenEvenTheFallbackCannotBeComputedTheStiffnessIsLetDown) {
  MotionModule m(test::realRobot(), test::realConfig());
  lola::SensorFrame frame = test::sittingFrame();
  for (int n = 0; n < 2000 && m.state() != State::Standing; ++n)
    follow(frame, m.tick(frame, {.stand = true, .stop = false}));
  ASSERT_EQ(m.state(), State::Standing);
  LoopReport report;
  int n = 0;
  for (; n < 1000 && !m.finished(); ++n) {
    (void)guardedTick(m, report, []() -> const lola::ActuatorFrame& {
      throw std::logic_error("broken for good");
    });
  }
  EXPECT_TRUE(m.finished());
  EXPECT_GT(n, 10) << "let down over several ticks, not at once";
  for (float s : m.lastCommand().stiffness) EXPECT_EQ(s, 0.0F);
  EXPECT_EQ(exitReasonName(ExitReason::Fault), "fault");
}

}  // namespace
}  // namespace naokick::app

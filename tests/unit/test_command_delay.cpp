// The delay line both fakelola bodies share: a reply shows exactly `frames` steps later.
#include <gtest/gtest.h>

#include <stdexcept>

#include "naokick/fakelola/command_delay.hpp"
#include "naokick/lola/decode.hpp"

namespace naokick::fakelola {
namespace {

constexpr std::uint16_t kPosition = lola::keyBit(lola::ActuatorKey::Position);

lola::ActuatorFrame replyAt(float position) {
  lola::ActuatorFrame a{};
  a.position.fill(position);
  return a;
}

// The step at which a command sent before step `sentBefore` first becomes effective.
int firstEffectiveStep(std::size_t frames, int sentBefore) {
  CommandDelay d(frames, JointCommand{});
  for (int step = 0; step < 20; ++step) {
    if (step == sentBefore) d.command(replyAt(1.0F), kPosition);
    if (d.step().position[0] == 1.0F) return step;
  }
  return -1;
}

TEST(CommandDelay, AReplyShowsExactlyTheDelayLater) {
  EXPECT_EQ(firstEffectiveStep(0, 5), 5)
      << "0 acts as 1: a reply cannot reach the frame it answers";
  EXPECT_EQ(firstEffectiveStep(1, 5), 5) << "one frame: the very next sensor frame";
  EXPECT_EQ(firstEffectiveStep(3, 5), 7) << "LoLA's three frames: reply to frame 4 drives frame 7";
  EXPECT_EQ(firstEffectiveStep(kMaxCommandDelayFrames, 5),
            5 + static_cast<int>(kMaxCommandDelayFrames) - 1);
}

TEST(CommandDelay, KeepsTheInitialCommandAndTheNewestApart) {
  JointCommand start{};
  start.position.fill(0.25F);
  CommandDelay d(3, start);
  d.command(replyAt(1.0F), kPosition);
  EXPECT_EQ(d.latest().position[0], 1.0F);
  EXPECT_EQ(d.step().position[0], 0.25F);
  EXPECT_EQ(d.effective().position[0], 0.25F);
  EXPECT_EQ(d.effective().stiffness[0], 0.0F) << "a reply without Stiffness leaves it";
}

TEST(CommandDelay, ALineLongerThanItHoldsIsRefusedByName) {
  try {
    CommandDelay d(kMaxCommandDelayFrames + 1, JointCommand{});
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("command delay of 11 frames"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace naokick::fakelola

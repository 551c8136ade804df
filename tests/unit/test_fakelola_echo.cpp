// The echo body as a pure class: 3-frame command latency, speed limit, limp joints, partial
// commands; the chest button schedule; the frames EchoSource sends.

#include <gtest/gtest.h>

#include "fixtures.hpp"
#include "naokick/fakelola/chest_presses.hpp"
#include "naokick/fakelola/echo_body.hpp"
#include "naokick/fakelola/echo_source.hpp"
#include "naokick/fakelola/sitting_pose.hpp"
#include "naokick/lola/decode.hpp"
#include "naokick/model/joint_limits.hpp"

namespace naokick::fakelola {
namespace {

using lola::ActuatorFrame;
using lola::ActuatorKey;
using lola::Joint;
using lola::JointArray;
using lola::keyBit;

constexpr std::uint16_t kPos = keyBit(ActuatorKey::Position);
constexpr std::uint16_t kStiff = keyBit(ActuatorKey::Stiffness);

/// Every joint in [-2, 2] at 1 rad/s: one frame moves at most 0.012 rad.
model::JointLimits uniformLimits(double speed = 1.0) {
  model::JointLimits l;
  for (auto& j : l) j = {-2.0, 2.0, speed};
  return l;
}

model::JointLimits realLimits() {
  return model::loadJointLimits(std::string(NAOKICK_CONFIG_DIR) + "/joints.yaml");
}

ActuatorFrame commandAll(float position, float stiffness) {
  ActuatorFrame f;
  f.position.fill(position);
  f.stiffness.fill(stiffness);
  return f;
}

TEST(EchoBody, StartsAtTheStartPoseLimp) {
  EchoBody body(uniformLimits(), JointArray<float>{});
  body.step();
  for (std::size_t i = 0; i < lola::kJointCount; ++i) {
    EXPECT_EQ(body.position()[i], 0.0F);
    EXPECT_EQ(body.stiffness()[i], 0.0F);
  }
}

TEST(EchoBody, SittingPoseIsClampedToTheJointLimits) {
  const auto limits = realLimits();
  EchoBody body(limits, sittingPosition());
  // The recorded knees and RElbowRoll lie just outside the limits.
  EXPECT_FLOAT_EQ(body.position()[Joint::LKneePitch], 2.1125F);
  EXPECT_FLOAT_EQ(body.position()[Joint::RKneePitch], 2.1201F);
  EXPECT_FLOAT_EQ(body.position()[Joint::RElbowRoll], 0.0349F);
  EXPECT_FLOAT_EQ(body.position()[Joint::LHipPitch], -1.44038F);  // inside: untouched
}

TEST(EchoBody, ReplyToFrameNShowsFirstInFrameNPlus3) {
  EchoBody body(uniformLimits(), JointArray<float>{});
  body.step();                                          // frame 0 produced
  body.command(commandAll(1.0F, 1.0F), kPos | kStiff);  // the reply to frame 0
  body.step();                                          // frame 1
  EXPECT_EQ(body.position()[Joint::HeadYaw], 0.0F);
  EXPECT_EQ(body.stiffness()[Joint::HeadYaw], 0.0F);
  body.step();  // frame 2
  EXPECT_EQ(body.position()[Joint::HeadYaw], 0.0F);
  EXPECT_EQ(body.stiffness()[Joint::HeadYaw], 0.0F);
  body.step();  // frame 3: the command is in force
  EXPECT_EQ(body.stiffness()[Joint::HeadYaw], 1.0F);
  EXPECT_NEAR(body.position()[Joint::HeadYaw], 0.012F, 1e-6F);
  EXPECT_EQ(body.latestCommand().position[Joint::HeadYaw], 1.0F);
}

TEST(EchoBody, EachCommandIsDelayedByThreeFrames) {
  EchoBody body(uniformLimits(), JointArray<float>{});
  // Stiffness ramps 0.1, 0.2, … as replies to frames 0, 1, …; frame n shows reply n-3.
  std::vector<float> shown;
  for (int n = 0; n < 8; ++n) {
    body.step();
    shown.push_back(body.stiffness()[Joint::LKneePitch]);
    body.command(commandAll(0.0F, 0.1F * static_cast<float>(n + 1)), kStiff);
  }
  EXPECT_EQ(shown[0], 0.0F);
  EXPECT_EQ(shown[1], 0.0F);
  EXPECT_EQ(shown[2], 0.0F);
  for (int n = 3; n < 8; ++n) EXPECT_FLOAT_EQ(shown[n], 0.1F * static_cast<float>(n - 2)) << n;
}

TEST(EchoBody, MovesNoFasterThanTheMotorSpeed) {
  model::JointLimits limits = uniformLimits(1.0);
  limits[Joint::LWristYaw].speedRadPerS = 24.6;  // a fast joint
  EchoBody body(limits, JointArray<float>{});
  body.command(commandAll(1.0F, 1.0F), kPos | kStiff);
  float prevHead = 0.0F;
  float prevWrist = 0.0F;
  for (int n = 0; n < 200; ++n) {
    body.step();
    const float head = body.position()[Joint::HeadYaw];
    const float wrist = body.position()[Joint::LWristYaw];
    EXPECT_LE(head - prevHead, 0.012F + 1e-6F);
    EXPECT_LE(wrist - prevWrist, 24.6F * 0.012F + 1e-5F);
    EXPECT_LE(head, 1.0F);
    EXPECT_LE(wrist, 1.0F);
    prevHead = head;
    prevWrist = wrist;
  }
  EXPECT_FLOAT_EQ(prevHead, 1.0F);   // 1 rad at 0.012 rad/frame: there after 84 effective frames
  EXPECT_FLOAT_EQ(prevWrist, 1.0F);  // reached in 4 effective frames
}

TEST(EchoBody, MovesDownwardToo) {
  EchoBody body(uniformLimits(), JointArray<float>{});
  body.command(commandAll(-0.1F, 1.0F), kPos | kStiff);
  for (int n = 0; n < 3; ++n) body.step();
  EXPECT_NEAR(body.position()[Joint::RAnkleRoll], -0.012F, 1e-6F);
}

TEST(EchoBody, LimpJointsStayPut) {
  EchoBody body(uniformLimits(), JointArray<float>{});
  body.command(commandAll(1.0F, 0.0F), kPos | kStiff);
  for (int n = 0; n < 50; ++n) body.step();
  for (float q : body.position()) EXPECT_EQ(q, 0.0F);
}

TEST(EchoBody, GoingLimpFreezesWhereTheJointIs) {
  EchoBody body(uniformLimits(), JointArray<float>{});
  body.command(commandAll(1.0F, 1.0F), kPos | kStiff);
  for (int n = 0; n < 10; ++n) body.step();  // 8 effective frames: 0.096 rad
  body.command(commandAll(1.0F, 0.0F), kStiff);
  for (int n = 0; n < 2; ++n) body.step();  // still stiff: two more steps
  const float frozen = body.position()[Joint::HeadPitch];
  EXPECT_NEAR(frozen, 0.12F, 1e-5F);
  for (int n = 0; n < 20; ++n) body.step();
  // The reply after frame 9 takes effect in frame 12: frames 10 and 11 still moved, then nothing.
  EXPECT_EQ(body.position()[Joint::HeadPitch], frozen);
  EXPECT_EQ(body.stiffness()[Joint::HeadPitch], 0.0F);
}

TEST(EchoBody, PartialRepliesKeepTheOtherKey) {
  EchoBody body(uniformLimits(), JointArray<float>{});
  // Stiffness alone: the position command is still the start pose, nothing moves.
  body.command(commandAll(1.5F, 1.0F), kStiff);
  for (int n = 0; n < 5; ++n) body.step();
  EXPECT_EQ(body.position()[Joint::LHipRoll], 0.0F);
  EXPECT_EQ(body.stiffness()[Joint::LHipRoll], 1.0F);
  // Position alone (its frame's Stiffness says 0, but the key is absent): the stiffness stays.
  body.command(commandAll(0.5F, 0.0F), kPos);
  for (int n = 0; n < 3; ++n) body.step();
  EXPECT_EQ(body.stiffness()[Joint::LHipRoll], 1.0F);
  EXPECT_NEAR(body.position()[Joint::LHipRoll], 0.012F, 1e-6F);
  // A reply with neither key (LEDs only) changes nothing.
  body.command(commandAll(-1.0F, 0.0F), keyBit(ActuatorKey::Chest));
  for (int n = 0; n < 3; ++n) body.step();
  EXPECT_EQ(body.latestCommand().position[Joint::LHipRoll], 0.5F);
  EXPECT_EQ(body.stiffness()[Joint::LHipRoll], 1.0F);
}

TEST(EchoBody, TargetsAreClampedToTheLimits) {
  model::JointLimits limits = uniformLimits(100.0);  // fast: one step reaches anything
  limits[Joint::HeadPitch] = {-0.672, 0.5149, 100.0};
  EchoBody body(limits, JointArray<float>{});
  body.command(commandAll(1.0F, 1.0F), kPos | kStiff);
  for (int n = 0; n < 5; ++n) body.step();
  EXPECT_FLOAT_EQ(body.position()[Joint::HeadPitch], 0.5149F);
  EXPECT_FLOAT_EQ(body.position()[Joint::HeadYaw], 1.0F);
}

TEST(ChestPresses, TenFramesFromEachStart) {
  const ChestPresses presses({100, 5});
  EXPECT_EQ(presses.value(0), 0.0F);
  EXPECT_EQ(presses.value(4), 0.0F);
  for (std::uint64_t f = 5; f < 15; ++f) EXPECT_EQ(presses.value(f), 1.0F) << f;
  EXPECT_EQ(presses.value(15), 0.0F);
  EXPECT_EQ(presses.value(99), 0.0F);
  EXPECT_EQ(presses.value(100), 1.0F);
  EXPECT_EQ(presses.value(109), 1.0F);
  EXPECT_EQ(presses.value(110), 0.0F);
}

TEST(ChestPresses, NoneAndOverlapping) {
  EXPECT_EQ(ChestPresses().value(0), 0.0F);
  const ChestPresses overlapping({0, 8});
  for (std::uint64_t f = 0; f < 18; ++f) EXPECT_EQ(overlapping.value(f), 1.0F) << f;
  EXPECT_EQ(overlapping.value(18), 0.0F);
}

TEST(SittingPose, MatchesTheFixture) {
  const auto json = test::readJson("lola-sensor-sitting.json");
  const auto pos = sittingPosition();
  const auto temp = sittingTemperature();
  for (std::size_t i = 0; i < lola::kJointCount; ++i) {
    EXPECT_FLOAT_EQ(pos[i], json["Position"][i].get<float>()) << lola::kJointNames[i];
    EXPECT_FLOAT_EQ(temp[i], json["Temperature"][i].get<float>()) << lola::kJointNames[i];
  }
  const auto battery = sittingBattery();
  EXPECT_FLOAT_EQ(battery.charge, json["Battery"][0].get<float>());
  EXPECT_FLOAT_EQ(battery.status, json["Battery"][1].get<float>());
  EXPECT_FLOAT_EQ(battery.current, json["Battery"][2].get<float>());
  EXPECT_FLOAT_EQ(battery.temperature, json["Battery"][3].get<float>());
  const auto config = sittingRobotConfig();
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_EQ(config[i], json["RobotConfig"][i].get<std::string>());
}

lola::SensorFrame decodeSensor(std::span<const char> bytes) {
  lola::FrameDecoder decoder;
  lola::SensorFrame f;
  const auto r = decoder.decodeSensor(bytes, f);
  EXPECT_TRUE(r.ok()) << r.describe();
  EXPECT_EQ(r.consumed, bytes.size());
  return f;
}

TEST(EchoSource, SendsRealSizedUprightStillFrames) {
  EchoSource source(realLimits(), ChestPresses());
  const auto bytes = source.nextFrame(0);
  ASSERT_EQ(bytes.size(), lola::kSensorFrameBytes);
  const lola::SensorFrame f = decodeSensor(bytes);
  EXPECT_EQ(f.accelerometer, (std::array<float, 3>{0.0F, 0.0F, -9.81F}));
  EXPECT_EQ(f.gyroscope, (std::array<float, 3>{}));
  EXPECT_EQ(f.angles, (std::array<float, 2>{}));
  for (float kg : f.fsr) EXPECT_FLOAT_EQ(kg, 0.67F);
  for (std::uint8_t s : f.status) EXPECT_EQ(s, 0);
  EXPECT_EQ(f.sonar, (std::array<float, 2>{0.2F, 0.2F}));
  EXPECT_EQ(f.temperature, sittingTemperature());
  EXPECT_EQ(f.battery, sittingBattery());
  EXPECT_EQ(f.robotConfig[0].view(), "P0000073A03S83I00011");
  EXPECT_EQ(f.robotConfig[3].view(), "6.0.0");
  EXPECT_EQ(f.position, source.body().position());
  EXPECT_FALSE(f.touched(lola::Touch::ChestButton));
}

TEST(EchoSource, ChestButtonInTheFrames) {
  EchoSource source(realLimits(), ChestPresses({3}));
  for (std::uint64_t n = 0; n < 16; ++n) {
    const lola::SensorFrame f = decodeSensor(source.nextFrame(n));
    EXPECT_EQ(f.touched(lola::Touch::ChestButton), n >= 3 && n < 13) << "frame " << n;
    EXPECT_FALSE(f.touched(lola::Touch::HeadFront));
  }
}

TEST(EchoSource, CommandsMoveTheMeasuredPosition) {
  const auto limits = realLimits();
  EchoSource source(limits, ChestPresses());
  const float start = source.body().position()[Joint::HeadYaw];
  ActuatorFrame reply = commandAll(0.0F, 0.0F);
  reply.position = source.body().position();
  reply.position[Joint::HeadYaw] = 1.0F;
  reply.stiffness[Joint::HeadYaw] = 0.8F;
  source.nextFrame(0);
  source.command(reply, kPos | kStiff);
  source.nextFrame(1);
  source.nextFrame(2);
  const lola::SensorFrame f = decodeSensor(source.nextFrame(3));
  EXPECT_NEAR(f.position[Joint::HeadYaw], start + 8.27F * 0.012F, 1e-5F);
  EXPECT_FLOAT_EQ(f.stiffness[Joint::HeadYaw], 0.8F);
  EXPECT_EQ(f.stiffness[Joint::HeadPitch], 0.0F);
  EXPECT_EQ(f.position[Joint::HeadPitch], source.body().position()[Joint::HeadPitch]);
}

}  // namespace
}  // namespace naokick::fakelola

// Proves the real-time path allocates nothing: global operator new is counted while a whole
// stand-up and sit-down runs through decode → tick → encode, frame by frame.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <optional>

#include "allocation_counter.hpp"
#include "motion_fixture.hpp"
#include "naokick/lola/decode.hpp"
#include "naokick/lola/encode.hpp"
#include "naokick/lola/frame_reader.hpp"
#include "naokick/motion/motion_module.hpp"

namespace naokick {
namespace {

TEST(NoAllocation, TheCounterSeesAllocations) {
  std::uint64_t seen = 0;
  {
    const test::CountAllocations counting;
    auto* p = new int(3);
    seen = counting.count();
    delete p;
  }
  EXPECT_EQ(seen, 1U) << "the counting operator new is in effect";
}

TEST(NoAllocation, DecodeTickEncodeThroughAWholeStandAndSit) {
  const auto& cfg = test::realConfig();
  motion::MotionModule module(test::realRobot(), cfg);
  lola::FrameDecoder decoder;
  lola::FrameReader reader;
  lola::FrameBuffer sensorBytes;
  lola::FrameBuffer actuatorBytes;
  lola::SensorFrame body = test::sittingFrame();
  for (auto& s : body.robotConfig) s.assign("P0000073A03S83I00011");
  lola::SensorFrame decoded;
  lola::ActuatorFrame echoed;
  // A planned trajectory (a knee dip) to play once standing: the kick's path through the tick,
  // its middle in single support so that the balance and the sag compensation run too (the
  // gyro below is live).
  auto dip = std::make_unique<model::JointTrajectory>();
  for (int k = 0; k < 300; ++k) {
    model::JointAngles q = cfg.stand.postureRad;
    q[lola::Joint::RKneePitch] += 0.1 * std::sin(std::numbers::pi * k / 299.0);
    dip->push(q, k >= 50 && k < 250 ? model::Support::Left : model::Support::Both);
  }
  body.gyroscope = {1e-3F, 0.0F, 0.0F};
  const motion::Requests requests{.stand = false, .stop = false, .play = dip.get()};

  std::optional<test::CountAllocations> counting;  // stops counting on any early return
  counting.emplace();
  int frames = 0;
  for (; frames < 3000 && !module.finished(); ++frames) {
    body.touch[0] = (frames == 10 || frames == 1200) ? 1.0F : 0.0F;
    // robot side: encode the sensor frame, deliver it in two short reads
    ASSERT_TRUE(lola::encodeSensor(body, sensorBytes));
    const auto bytes = sensorBytes.bytes();
    auto w = reader.writable();
    std::copy(bytes.begin(), bytes.begin() + 300, w.begin());
    reader.commit(300);
    ASSERT_EQ(reader.takeNewest(decoder, decoded), lola::TakeResult::Nothing);
    w = reader.writable();
    std::copy(bytes.begin() + 300, bytes.end(), w.begin());
    reader.commit(bytes.size() - 300);
    ASSERT_EQ(reader.takeNewest(decoder, decoded), lola::TakeResult::Frame);
    // module side: the tick and the answer
    const lola::ActuatorFrame& cmd = module.tick(decoded, requests);
    ASSERT_TRUE(lola::encodeActuator(cmd, actuatorBytes));
    // robot side again: read the command
    ASSERT_TRUE(decoder.decodeActuator(actuatorBytes.bytes(), echoed).ok());
    for (std::size_t i = 0; i < lola::kJointCount; ++i) {
      if (echoed.stiffness[i] > 0.0F) body.position[i] = echoed.position[i];
    }
  }
  const std::uint64_t allocations = counting->count();
  counting.reset();
  EXPECT_TRUE(module.finished()) << "stood up and sat down within " << frames << " frames";
  EXPECT_EQ(module.playsCompleted(), 1U) << "the trajectory was played in between";
  EXPECT_GT(frames, 500);
  EXPECT_EQ(allocations, 0U);
  EXPECT_TRUE(module.balance().imuLive());
  EXPECT_GT(module.sag().maxCorrectionRad(), 0.0) << "the sag compensation ran in the ticks";
}

}  // namespace
}  // namespace naokick

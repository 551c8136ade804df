// Proves the real-time path allocates nothing: global operator new is counted while a whole
// stand-up and sit-down runs through decode → tick → encode, frame by frame.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <optional>

#include "allocation_counter.hpp"
#include "motion_fixture.hpp"
#include "naokick/lola/cycle.hpp"
#include "naokick/lola/decode.hpp"
#include "naokick/lola/encode.hpp"
#include "naokick/lola/frame_log.hpp"
#include "naokick/lola/frame_reader.hpp"
#include "naokick/motion/motion_module.hpp"
#include "naokick/walk/leg_odometry.hpp"
#include "naokick/walk/walk_plan.hpp"
#include "temp_dir.hpp"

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

struct TickRun {
  std::uint64_t allocations = 0;
  int frames = 0;
  bool finished = false;
  std::uint64_t playsCompleted = 0;
  std::uint64_t continuationsTaken = 0;
  bool imuLive = false;
  double maxSagCorrectionRad = 0.0;
  walk::OdometryEstimate odometry;  // updated after every answer, as the loop does
};

/// Stand (chest press at frame 10), play a knee dip, sit (press at frame 1200) — or, from
/// `faultAtFrame` on, the fault's hold and sit-down — decode → tick → encode every frame, with
/// the allocations counted.
TickRun standPlaySit(int faultAtFrame, const model::JointTrajectory* play = nullptr,
                     const motion::Continuation& continuation = {}) {
  TickRun run;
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
  walk::LegOdometry odometry(test::realRobot().model);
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
  const motion::Requests requests{.stand = false,
                                  .stop = false,
                                  .play = play != nullptr ? play : dip.get(),
                                  .continuation = continuation};

  std::optional<test::CountAllocations> counting;  // stops counting on any early return
  counting.emplace();
  int frames = 0;
  for (; frames < 3000 && !module.finished(); ++frames) {
    body.touch[0] = (frames == 10 || frames == 1200) ? 1.0F : 0.0F;
    if (frames == faultAtFrame) module.onFault(motion::Fault::TickThrew);
    // robot side: encode the sensor frame, deliver it in two short reads
    if (!lola::encodeSensor(body, sensorBytes)) return run;
    const auto bytes = sensorBytes.bytes();
    auto w = reader.writable();
    std::copy(bytes.begin(), bytes.begin() + 300, w.begin());
    reader.commit(300);
    if (reader.takeNewest(decoder, decoded) != lola::TakeResult::Nothing) return run;
    w = reader.writable();
    std::copy(bytes.begin() + 300, bytes.end(), w.begin());
    reader.commit(bytes.size() - 300);
    if (reader.takeNewest(decoder, decoded) != lola::TakeResult::Frame) return run;
    // module side: the tick and the answer
    const lola::ActuatorFrame& cmd = module.tick(decoded, requests);
    if (!lola::encodeActuator(cmd, actuatorBytes)) return run;
    odometry.update(decoded, lola::kCycleS);
    // robot side again: read the command
    if (!decoder.decodeActuator(actuatorBytes.bytes(), echoed).ok()) return run;
    for (std::size_t i = 0; i < lola::kJointCount; ++i) {
      if (echoed.stiffness[i] > 0.0F) body.position[i] = echoed.position[i];
    }
  }
  run.allocations = counting->count();
  counting.reset();
  run.frames = frames;
  run.finished = module.finished();
  run.playsCompleted = module.playsCompleted();
  run.continuationsTaken = module.continuationsTaken();
  run.imuLive = module.balance().imuLive();
  run.maxSagCorrectionRad = module.sag().maxCorrectionRad();
  run.odometry = odometry.estimate();
  return run;
}

TEST(NoAllocation, DecodeTickEncodeThroughAWholeStandAndSit) {
  const TickRun run = standPlaySit(-1);
  EXPECT_TRUE(run.finished) << "stood up and sat down within " << run.frames << " frames";
  EXPECT_EQ(run.playsCompleted, 1U) << "the trajectory was played in between";
  EXPECT_GT(run.frames, 500);
  EXPECT_EQ(run.allocations, 0U);
  EXPECT_TRUE(run.imuLive);
  EXPECT_GT(run.maxSagCorrectionRad, 0.0) << "the sag compensation ran in the ticks";
}

/// A walk (walk/, planned before the count) is played through the same tick: its supports
/// alternate, so the balance and the sag compensation switch legs every step.
TEST(NoAllocation, DecodeTickEncodeThroughAWalk) {
  const auto& cfg = test::realConfig();
  const walk::WalkConfig walkCfg =
      walk::loadWalkConfig(std::filesystem::path(NAOKICK_CONFIG_DIR) / "walk.yaml");
  const walk::WalkPlan plan =
      walk::planWalk({test::realRobot(), cfg.stand.postureRad, cfg.safety.speedFraction}, walkCfg,
                     walk::velocityRequest(0.1, 0.0, 0.2, 2.0));
  ASSERT_TRUE(plan.accepted) << plan.message;
  const TickRun run = standPlaySit(-1, plan.trajectory.get());
  EXPECT_TRUE(run.finished) << "stood up and sat down within " << run.frames << " frames";
  EXPECT_EQ(run.playsCompleted, 1U) << "the walk was played in between";
  EXPECT_EQ(run.allocations, 0U);
  EXPECT_EQ(run.odometry.updates, static_cast<std::uint64_t>(run.frames)) << "every frame";
  EXPECT_GT(run.odometry.pathM, 0.05) << "the odometry followed the walk's legs";
}

/// The same walk changed under way (walk::planWalkOn, planned before the count): the tick
/// switches to the new trajectory on the boundary's cycle.
TEST(NoAllocation, DecodeTickEncodeThroughAWalkChangedUnderWay) {
  const auto& cfg = test::realConfig();
  const walk::WalkConfig walkCfg =
      walk::loadWalkConfig(std::filesystem::path(NAOKICK_CONFIG_DIR) / "walk.yaml");
  const walk::WalkBody body{test::realRobot(), cfg.stand.postureRad, cfg.safety.speedFraction};
  const walk::WalkPlan plan = walk::planWalk(body, walkCfg, walk::velocityRequest(0.1, 0, 0, 2.0));
  ASSERT_TRUE(plan.accepted) << plan.message;
  const walk::WalkBoundary& b = plan.boundaries[4];
  const walk::WalkPlan on =
      walk::planWalkOn(body, walkCfg, b, walk::velocityRequest(0.0, 0.05, -0.3, 2.0));
  ASSERT_TRUE(on.accepted) << on.message;
  const TickRun run =
      standPlaySit(-1, plan.trajectory.get(), {plan.trajectory.get(), b.tick, on.trajectory.get()});
  EXPECT_TRUE(run.finished) << "stood up and sat down within " << run.frames << " frames";
  EXPECT_EQ(run.continuationsTaken, 1U);
  EXPECT_EQ(run.playsCompleted, 1U);
  EXPECT_EQ(run.allocations, 0U);
}

/// A fault in the middle of the play: the hold, the sit-down and the release allocate nothing.
TEST(NoAllocation, DecodeTickEncodeThroughAFaultWhilePlaying) {
  const TickRun run = standPlaySit(500);
  EXPECT_TRUE(run.finished) << "held, sat down and released within " << run.frames << " frames";
  EXPECT_EQ(run.playsCompleted, 0U) << "the fault stopped the play";
  EXPECT_LT(run.frames, 1200) << "done before the second chest press";
  EXPECT_GT(run.frames, 500 + 42 + 100) << "the hold and a sit-down of seconds";
  EXPECT_EQ(run.allocations, 0U);
}

/// One cycle through the real path: the robot's frame encoded and decoded, the tick, the
/// command encoded and decoded, the body following it. False if a step failed.
struct RoundTrip {
  lola::FrameDecoder decoder;
  lola::FrameReader reader;
  lola::FrameBuffer sensorBytes;
  lola::FrameBuffer actuatorBytes;
  lola::SensorFrame decoded;
  lola::ActuatorFrame echoed;

  bool run(motion::MotionModule& module, lola::SensorFrame& body, const motion::Requests& req) {
    if (!lola::encodeSensor(body, sensorBytes)) return false;
    const auto bytes = sensorBytes.bytes();
    auto w = reader.writable();
    std::copy(bytes.begin(), bytes.end(), w.begin());
    reader.commit(bytes.size());
    if (reader.takeNewest(decoder, decoded) != lola::TakeResult::Frame) return false;
    const lola::ActuatorFrame& cmd = module.tick(decoded, req);
    if (!lola::encodeActuator(cmd, actuatorBytes)) return false;
    if (!decoder.decodeActuator(actuatorBytes.bytes(), echoed).ok()) return false;
    for (std::size_t i = 0; i < lola::kJointCount; ++i) {
      if (echoed.stiffness[i] > 0.0F) body.position[i] = echoed.position[i];
    }
    return true;
  }
};

/// Issue 19: implausible frames, a hot joint, an empty battery's warning and a fall, from the
/// stand to the fall's release, through decode → tick → encode, allocating nothing.
TEST(NoAllocation, ImplausibleFramesRobotLimitsAndAFallAllocateNothing) {
  const auto& cfg = test::realConfig();
  motion::MotionModule module(test::realRobot(), cfg);
  auto trip = std::make_unique<RoundTrip>();
  lola::SensorFrame body = test::sittingFrame();
  const motion::Requests requests{.stand = true, .stop = false};
  std::optional<test::CountAllocations> counting;
  counting.emplace();
  int frames = 0;
  bool ok = true;
  for (; frames < 3000 && ok && !module.finished(); ++frames) {
    lola::SensorFrame sent = body;
    if (frames == 5 || frames == 400) sent.position[lola::Joint::LHipPitch] = 1e6F;
    if (frames == 410) sent.gyroscope = {0.0F, 400.0F, 0.0F};
    if (frames >= 450) sent.temperature[lola::Joint::RKneePitch] = 70.0F;
    if (frames >= 450) sent.battery.charge = 0.2F;
    if (frames >= 600) {  // tipping forward at 2 rad/s
      const double pitch = std::min(1.5, 2.0 * motion::kCycleS * (frames - 600));
      sent.angles = {0.0F, static_cast<float>(pitch)};
      sent.accelerometer = {static_cast<float>(9.81 * std::sin(pitch)), 0.0F,
                            static_cast<float>(-9.81 * std::cos(pitch))};
    }
    const float hip = body.position[lola::Joint::LHipPitch];
    ok = trip->run(module, sent, requests);
    body.position = sent.position;
    if (sent.position[lola::Joint::LHipPitch] == 1e6F) body.position[lola::Joint::LHipPitch] = hip;
  }
  const std::uint64_t allocations = counting->count();
  counting.reset();
  ASSERT_TRUE(ok) << "frame " << frames;
  EXPECT_TRUE(module.finished()) << motion::stateName(module.state());
  EXPECT_EQ(allocations, 0U);
  EXPECT_EQ(module.stats().implausibleFrames, 3U);
  EXPECT_EQ(module.stats().falls, 1U);
  EXPECT_EQ(module.robotLimits().counters().temperatureWarnings, 1U);
  EXPECT_EQ(module.robotLimits().counters().batteryWarnings, 1U);
}

/// The reader's other paths with a recorder: stale frames, a faulty frame and garbage in one
/// read, each pushed to the recorder's ring; nothing allocated.
TEST(NoAllocation, TheReaderRecordsStaleFaultyAndGarbageWithoutAllocating) {
  test::TempDir dir("noalloc");
  lola::FrameLogWriter log((dir / "r.log").string());
  lola::FrameReader reader;
  reader.setRecorder(&log);
  lola::FrameDecoder decoder;
  lola::FrameBuffer frame;
  ASSERT_TRUE(lola::encodeSensor(test::sittingFrame(), frame));
  const std::vector<char> faulty = {static_cast<char>(0x81), static_cast<char>(0xa1), 'x', 0x01};
  const std::vector<char> garbage(300, static_cast<char>(0xc1));
  lola::SensorFrame out;
  int frames = 0;
  std::optional<test::CountAllocations> counting;
  counting.emplace();
  for (int k = 0; k < 50; ++k) {
    for (const auto& piece : {std::span<const char>(frame.bytes()), std::span<const char>(faulty),
                              std::span<const char>(garbage), std::span<const char>(frame.bytes()),
                              std::span<const char>(frame.bytes())}) {
      const auto w = reader.writable();
      std::copy(piece.begin(), piece.end(), w.begin());
      reader.commit(piece.size());
      reader.decode(decoder);
    }
    if (reader.takeNewest(decoder, out) == lola::TakeResult::Frame) ++frames;
  }
  const std::uint64_t allocations = counting->count();
  counting.reset();
  EXPECT_EQ(allocations, 0U);
  EXPECT_EQ(frames, 50);
  EXPECT_EQ(reader.stats().dropped, 100U);
  EXPECT_EQ(reader.stats().resyncs, 50U);
}

}  // namespace
}  // namespace naokick

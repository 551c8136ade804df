// The Server over a real Unix socket in this process: clocking, accounting, reconnects, the
// frame log. Timing-dependent numbers (latency, missed cycles) are only checked loosely: the
// test machine may be busy.

#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <boost/asio/connect.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/local/stream_protocol.hpp>
#include <boost/asio/read.hpp>
#include <boost/asio/write.hpp>
#include <filesystem>
#include <fstream>
#include <thread>

#include "naokick/fakelola/echo_source.hpp"
#include "naokick/fakelola/server.hpp"
#include "naokick/lola/decode.hpp"
#include "naokick/lola/encode.hpp"
#include "naokick/lola/frame_log.hpp"
#include "naokick/model/joint_limits.hpp"

namespace naokick::fakelola {
namespace {

namespace asio = boost::asio;
using asio::local::stream_protocol;

model::JointLimits realLimits() {
  return model::loadJointLimits(std::string(NAOKICK_CONFIG_DIR) + "/joints.yaml");
}

std::string socketPath(const char* name) {
  return ::testing::TempDir() + "fl-" + std::to_string(::getpid()) + "-" + name + ".sock";
}

/// A minimal LoLA client: reads `frames` sensor frames (or until the server closes) and answers
/// each with `reply`. Returns the frames read.
std::vector<lola::SensorFrame> runClient(const std::string& path, std::span<const char> reply,
                                         std::size_t frames) {
  asio::io_context io;
  stream_protocol::socket s(io);
  s.connect(stream_protocol::endpoint(path));
  lola::FrameDecoder decoder;
  std::vector<lola::SensorFrame> got;
  std::array<char, lola::kSensorFrameBytes> buf{};
  while (got.size() < frames) {
    boost::system::error_code ec;
    asio::read(s, asio::buffer(buf), ec);
    if (ec) break;
    lola::SensorFrame f;
    EXPECT_TRUE(decoder.decodeSensor(buf, f).ok());
    got.push_back(f);
    asio::write(s, asio::buffer(reply.data(), reply.size()), ec);
    if (ec) break;
  }
  return got;
}

std::vector<char> validReply(const model::JointLimits& limits) {
  lola::ActuatorFrame f;
  for (std::size_t i = 0; i < lola::kJointCount; ++i) {
    f.position[i] = static_cast<float>((limits[i].minRad + limits[i].maxRad) / 2);
    f.stiffness[i] = 0.7F;
  }
  lola::FrameBuffer buf;
  lola::encodeActuator(f, buf);
  return {buf.bytes().begin(), buf.bytes().end()};
}

TEST(FakelolaServer, SendsFramesAndCountsReplies) {
  const auto limits = realLimits();
  EchoSource source(limits, ChestPresses({4}));
  ServerOptions options;
  options.socketPath = socketPath("count");
  options.maxFrames = 25;
  Server server(options, source, limits);
  Report report;
  std::thread t([&] { report = server.run(); });
  const auto reply = validReply(limits);
  const auto frames = runClient(options.socketPath, reply, 1000);
  t.join();
  EXPECT_EQ(frames.size(), 25U);
  EXPECT_EQ(report.stopReason, "frames");
  EXPECT_EQ(report.replies.framesSent, 25U);
  EXPECT_EQ(report.clientsConnected, 1U);
  EXPECT_GE(report.replies.repliesValid, 20U);
  EXPECT_LE(report.replies.missedCycles, 5U);
  // A reply just after the next frame (a stall) answers that frame; its own then counts extra.
  EXPECT_LE(report.replies.extraReplies, report.replies.missedCycles);
  EXPECT_EQ(report.sendJitterUs.count, 25U);
  EXPECT_FLOAT_EQ(report.finalCommandedStiffness[lola::Joint::HeadYaw], 0.7F);
  ASSERT_EQ(frames.size(), 25U);
  EXPECT_FALSE(frames[3].touched(lola::Touch::ChestButton));
  EXPECT_TRUE(frames[4].touched(lola::Touch::ChestButton));
  EXPECT_TRUE(frames[13].touched(lola::Touch::ChestButton));
  EXPECT_FALSE(frames[14].touched(lola::Touch::ChestButton));
  EXPECT_FALSE(std::filesystem::exists(options.socketPath));  // cleaned up
}

TEST(FakelolaServer, AcceptsANewClientAfterTheFirstLeft) {
  const auto limits = realLimits();
  EchoSource source(limits, ChestPresses());
  ServerOptions options;
  options.socketPath = socketPath("reconnect");
  options.maxFrames = 20;
  Server server(options, source, limits);
  Report report;
  std::thread t([&] { report = server.run(); });
  const auto reply = validReply(limits);
  const auto first = runClient(options.socketPath, reply, 5);
  const auto second = runClient(options.socketPath, reply, 1000);
  t.join();
  EXPECT_EQ(first.size(), 5U);
  EXPECT_GE(second.size(), 13U);  // the first client may have been sent a frame it never read
  EXPECT_EQ(report.clientsConnected, 2U);
  EXPECT_EQ(report.replies.framesSent, 20U);
}

TEST(FakelolaServer, ExitOnDisconnectAndRecord) {
  const auto limits = realLimits();
  EchoSource source(limits, ChestPresses());
  ServerOptions options;
  options.socketPath = socketPath("record");
  options.exitOnDisconnect = true;
  options.recordPath = ::testing::TempDir() + "fl-" + std::to_string(::getpid()) + "-record.log";
  Report report;
  {
    Server server(options, source, limits);
    std::thread t([&] { report = server.run(); });
    runClient(options.socketPath, validReply(limits), 8);
    t.join();
  }  // the frame log is complete once the server is gone
  EXPECT_EQ(report.stopReason, "client_disconnected");
  EXPECT_GE(report.replies.framesSent, 8U);
  const auto records = lola::readFrameLog(options.recordPath);
  std::size_t sensor = 0;
  std::size_t actuator = 0;
  for (const auto& r : records) {
    if (r.direction == lola::Direction::Sensor) {
      ++sensor;
      EXPECT_EQ(r.bytes.size(), lola::kSensorFrameBytes);
    } else {
      ++actuator;
      EXPECT_EQ(r.bytes.size(), lola::kActuatorFrameBytes);
    }
  }
  EXPECT_EQ(sensor, report.replies.framesSent);
  EXPECT_EQ(actuator, 8U);
  std::filesystem::remove(options.recordPath);
}

TEST(FakelolaServer, RefusesToDeleteAFileThatIsNotASocket) {
  const auto limits = realLimits();
  EchoSource source(limits, ChestPresses());
  ServerOptions options;
  options.socketPath = socketPath("notasocket");
  { std::ofstream(options.socketPath) << "data"; }
  EXPECT_THROW(Server(options, source, limits), std::runtime_error);
  EXPECT_TRUE(std::filesystem::exists(options.socketPath));
  std::filesystem::remove(options.socketPath);
}

}  // namespace
}  // namespace naokick::fakelola

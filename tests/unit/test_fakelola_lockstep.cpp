// fakelola's lockstep clock (ServerOptions::lockstep): a frame per reply instead of every 12 ms,
// over a real Unix socket in this process. Wall-time checks are gross (the test machine may be
// busy); what lockstep makes deterministic (missed cycles, the call order) is checked exactly.

#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <array>
#include <boost/asio/io_context.hpp>
#include <boost/asio/local/stream_protocol.hpp>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <functional>
#include <future>
#include <string>
#include <thread>
#include <vector>

#include "naokick/fakelola/echo_source.hpp"
#include "naokick/fakelola/report.hpp"
#include "naokick/fakelola/server.hpp"
#include "naokick/lola/cycle.hpp"
#include "naokick/lola/encode.hpp"
#include "naokick/lola/frame_log.hpp"
#include "naokick/lola/frames.hpp"
#include "naokick/model/joint_limits.hpp"

namespace naokick::fakelola {
namespace {

namespace asio = boost::asio;
using asio::local::stream_protocol;
using namespace std::chrono_literals;

model::JointLimits realLimits() {
  return model::loadJointLimits(std::string(NAOKICK_CONFIG_DIR) + "/joints.yaml");
}

std::string socketPath(const char* name) {
  return ::testing::TempDir() + "fl-" + std::to_string(::getpid()) + "-ls-" + name + ".sock";
}

std::vector<char> encode(const lola::ActuatorFrame& f) {
  lola::FrameBuffer buf;
  lola::encodeActuator(f, buf);
  return {buf.bytes().begin(), buf.bytes().end()};
}

std::vector<char> validReply(const model::JointLimits& limits) {
  lola::ActuatorFrame f;
  for (std::size_t i = 0; i < lola::kJointCount; ++i) {
    f.position[i] = static_cast<float>((limits[i].minRad + limits[i].maxRad) / 2);
    f.stiffness[i] = 0.7F;
  }
  return encode(f);
}

std::vector<char> outOfLimitsReply(const model::JointLimits& limits) {
  lola::ActuatorFrame f;
  for (std::size_t i = 0; i < lola::kJointCount; ++i) {
    f.position[i] = static_cast<float>((limits[i].minRad + limits[i].maxRad) / 2);
    f.stiffness[i] = 0.7F;
  }
  f.position[0] = static_cast<float>(limits[0].maxRad + 1.0);
  return encode(f);
}

/// How the test client behaves.
struct ClientPlan {
  std::chrono::milliseconds delay{0};  // before each reply
  // Which frames (by index) get a reply.
  std::function<bool(std::size_t)> answers = [](std::size_t) { return true; };
  std::size_t frames = 100000;  // read at most this many, then disconnect
};

/// A LoLA client: reads sensor frames until the server closes (or `plan.frames`), answering
/// those `plan.answers` picks with `reply` after `plan.delay`. Returns when each frame arrived.
/// Plain blocking recv with SO_RCVTIMEO (asio's synchronous read would poll past it): a read
/// that waits more than 5 s gives up, so a broken server fails the test instead of hanging it.
std::vector<Clock::time_point> runClient(const std::string& path, std::span<const char> reply,
                                         const ClientPlan& plan = {}) {
  asio::io_context io;
  stream_protocol::socket s(io);
  s.connect(stream_protocol::endpoint(path));
  const int fd = s.native_handle();
  const timeval readTimeout{5, 0};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &readTimeout, sizeof readTimeout);
  std::vector<Clock::time_point> arrived;
  std::array<char, lola::kSensorFrameBytes> buf{};
  while (arrived.size() < plan.frames) {
    std::size_t got = 0;
    while (got < buf.size()) {
      const ssize_t n = ::recv(fd, buf.data() + got, buf.size() - got, 0);
      if (n <= 0) return arrived;  // closed, or nothing for 5 s
      got += static_cast<std::size_t>(n);
    }
    arrived.push_back(Clock::now());
    if (!plan.answers(arrived.size() - 1)) continue;
    if (plan.delay > 0ms) std::this_thread::sleep_for(plan.delay);
    if (::send(fd, reply.data(), reply.size(), MSG_NOSIGNAL) != static_cast<ssize_t>(reply.size()))
      return arrived;
  }
  return arrived;
}

/// Server::run() on its own thread. finish() waits for it; a server that does not stop within
/// the limit is stopped with SIGTERM (its own signal handling) and fails the test.
class ServerThread {
 public:
  explicit ServerThread(Server& server)
      : start_(Clock::now()),
        done_(std::async(std::launch::async, [&server] { return server.run(); })) {}

  Report finish(std::chrono::seconds limit = 10s) {
    if (done_.wait_for(limit) != std::future_status::ready) {
      ADD_FAILURE() << "the server did not stop within " << limit.count() << " s";
      ::kill(::getpid(), SIGTERM);
    }
    Report r = done_.get();
    elapsed_ = Clock::now() - start_;
    return r;
  }
  /// From start to the end of finish().
  Clock::duration elapsed() const { return elapsed_; }

 private:
  Clock::time_point start_;
  std::future<Report> done_;
  Clock::duration elapsed_{};
};

ServerOptions lockstepOptions(const char* name, std::uint64_t frames) {
  ServerOptions o;
  o.socketPath = socketPath(name);
  o.maxFrames = frames;
  o.lockstep = true;
  return o;
}

double ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

TEST(FakelolaLockstep, AnsweredAtOnceFramesComeFarFasterThanEvery12ms) {
  const auto limits = realLimits();
  EchoSource source(limits, ChestPresses());
  const auto options = lockstepOptions("fast", 500);
  Server server(options, source, limits);
  ServerThread run(server);
  const auto arrived = runClient(options.socketPath, validReply(limits));
  const Report report = run.finish();
  EXPECT_LT(run.elapsed(), 3s) << ms(run.elapsed()) << " ms; 500 x 12 ms would be 6 s";
  EXPECT_EQ(arrived.size(), 500U);
  EXPECT_EQ(report.stopReason, "frames");
  EXPECT_EQ(report.replies.framesSent, 500U);
  EXPECT_EQ(report.replies.repliesValid, 500U);  // the last frame's reply is awaited, too
  EXPECT_EQ(report.replies.missedCycles, 0U);
  EXPECT_EQ(report.replies.extraReplies, 0U);
  EXPECT_EQ(report.latencyUs.count, 500U);
  EXPECT_EQ(report.sendsSkipped, 0U);
  EXPECT_FLOAT_EQ(report.finalCommandedStiffness[lola::Joint::HeadYaw], 0.7F);
  EXPECT_FALSE(std::filesystem::exists(options.socketPath));  // cleaned up
}

TEST(FakelolaLockstep, ASlowClientMissesNothing) {
  const auto limits = realLimits();
  EchoSource source(limits, ChestPresses());
  const auto options = lockstepOptions("slow", 15);
  Server server(options, source, limits);
  ServerThread run(server);
  ClientPlan plan;
  plan.delay = 30ms;  // 2.5 cycles: in real time every other frame would be missed
  const auto arrived = runClient(options.socketPath, validReply(limits), plan);
  const Report report = run.finish();
  EXPECT_EQ(arrived.size(), 15U);
  EXPECT_EQ(report.replies.framesSent, 15U);
  EXPECT_EQ(report.replies.repliesValid, 15U);
  EXPECT_EQ(report.replies.missedCycles, 0U);
  EXPECT_EQ(report.replies.extraReplies, 0U);
  EXPECT_GE(report.latencyUs.p50, 30000.0);  // latency is still reply time - send time
  EXPECT_GE(run.elapsed(), 15 * 30ms);
}

// The contrast: the same client against the 12 ms clock does miss cycles.
TEST(FakelolaLockstep, TheSameSlowClientMissesCyclesInRealTime) {
  const auto limits = realLimits();
  EchoSource source(limits, ChestPresses());
  auto options = lockstepOptions("slow-rt", 15);
  options.lockstep = false;
  Server server(options, source, limits);
  ServerThread run(server);
  ClientPlan plan;
  plan.delay = 30ms;
  runClient(options.socketPath, validReply(limits), plan);
  const Report report = run.finish();
  EXPECT_EQ(report.replies.framesSent, 15U);
  EXPECT_GT(report.replies.missedCycles, 0U);
}

TEST(FakelolaLockstep, InvalidRepliesAnswerAFrameToo) {
  const auto limits = realLimits();
  EchoSource source(limits, ChestPresses());
  const auto options = lockstepOptions("invalid", 10);
  Server server(options, source, limits);
  ServerThread run(server);
  ClientPlan plan;
  plan.delay = 25ms;  // slower than 12 ms, so the next frame must have waited for the reply
  const auto arrived = runClient(options.socketPath, outOfLimitsReply(limits), plan);
  const Report report = run.finish();
  EXPECT_EQ(arrived.size(), 10U);
  EXPECT_EQ(report.replies.framesSent, 10U);
  EXPECT_EQ(report.replies.repliesValid, 0U);
  EXPECT_EQ(report.replies.invalid(ReplyOutcome::OutOfLimits), 10U);
  EXPECT_EQ(report.replies.missedCycles, 0U);
  EXPECT_EQ(report.replies.extraReplies, 0U);
  EXPECT_EQ(report.latencyUs.count, 10U);
}

TEST(FakelolaLockstep, WithoutAReplyTheNextFrameGoesOutAfterTheTimeoutAsAMissedCycle) {
  const auto limits = realLimits();
  EchoSource source(limits, ChestPresses());
  auto options = lockstepOptions("stall", 10);
  options.lockstepTimeout = 100ms;
  Server server(options, source, limits);
  ServerThread run(server);
  ClientPlan plan;
  plan.answers = [](std::size_t frame) { return frame != 3 && frame != 4; };  // then resumes
  const auto arrived = runClient(options.socketPath, validReply(limits), plan);
  const Report report = run.finish();
  ASSERT_EQ(arrived.size(), 10U);
  EXPECT_EQ(report.stopReason, "frames");
  EXPECT_EQ(report.replies.framesSent, 10U);
  EXPECT_EQ(report.replies.missedCycles, 2U);
  EXPECT_EQ(report.replies.repliesValid, 8U);
  EXPECT_EQ(report.replies.extraReplies, 0U);
  // Frames 4 and 5 waited for the timeout (a timer waits at least its time; 5 ms slack for
  // the client's own clock reading).
  EXPECT_GE(arrived[4] - arrived[3], 95ms) << ms(arrived[4] - arrived[3]);
  EXPECT_GE(arrived[5] - arrived[4], 95ms) << ms(arrived[5] - arrived[4]);
  // The short timeout was used, not the default 1000 ms (gross: the machine may be busy).
  EXPECT_LT(run.elapsed(), 1500ms) << ms(run.elapsed());
}

TEST(FakelolaLockstep, AStalledClientStillEndsTheRun) {
  const auto limits = realLimits();
  EchoSource source(limits, ChestPresses());
  auto options = lockstepOptions("dead", 4);
  options.lockstepTimeout = 50ms;
  Server server(options, source, limits);
  ServerThread run(server);
  ClientPlan plan;
  plan.answers = [](std::size_t) { return false; };
  const auto arrived = runClient(options.socketPath, validReply(limits), plan);
  const Report report = run.finish();
  EXPECT_EQ(arrived.size(), 4U);
  EXPECT_EQ(report.stopReason, "frames");
  EXPECT_EQ(report.replies.missedCycles, 4U);  // the last one's timeout ended the run
  EXPECT_EQ(report.replies.repliesValid, 0U);
  EXPECT_EQ(report.latencyUs.count, 0U);
}

/// Records the order in which the server calls the source.
class RecordingSource final : public SensorSource {
 public:
  struct Call {
    char what;  // 'N': nextFrame, 'C': command
    std::uint64_t frame;
    bool operator==(const Call&) const = default;
  };

  explicit RecordingSource(const model::JointLimits& limits) : echo_(limits, ChestPresses()) {}

  std::span<const char> nextFrame(std::uint64_t frame) override {
    calls.push_back({'N', frame});
    return echo_.nextFrame(frame);
  }
  void command(const lola::ActuatorFrame& reply, std::uint16_t keyMask) override {
    calls.push_back({'C', calls.empty() ? 0 : calls.back().frame});
    echo_.command(reply, keyMask);
  }
  lola::JointArray<float> measuredPosition() const override { return echo_.measuredPosition(); }

  std::vector<Call> calls;

 private:
  EchoSource echo_;
};

std::string describe(const std::vector<RecordingSource::Call>& calls) {
  std::string s;
  for (const auto& c : calls) s += std::string(1, c.what) + std::to_string(c.frame) + " ";
  return s;
}

TEST(FakelolaLockstep, EachNextFrameComesAfterTheCommandOfThePreviousFramesReply) {
  const auto limits = realLimits();
  RecordingSource source(limits);
  const auto options = lockstepOptions("order", 20);
  Server server(options, source, limits);
  ServerThread run(server);
  ClientPlan plan;
  plan.delay = 15ms;  // longer than a cycle: a 12 ms clock would call nextFrame first
  runClient(options.socketPath, validReply(limits), plan);
  const Report report = run.finish();
  std::vector<RecordingSource::Call> expected;
  for (std::uint64_t n = 0; n < 20; ++n) {
    expected.push_back({'N', n});
    expected.push_back({'C', n});  // the command of the reply to frame n
  }
  EXPECT_EQ(source.calls, expected) << describe(source.calls);
  EXPECT_EQ(report.replies.missedCycles, 0U);
}

TEST(FakelolaLockstep, TheReportSaysWhichClock) {
  const auto limits = realLimits();
  EchoSource source(limits, ChestPresses());
  Report lockstep;
  Report realtime;
  {
    const auto options = lockstepOptions("clock-ls", 5);
    Server server(options, source, limits);
    ServerThread run(server);
    runClient(options.socketPath, validReply(limits));
    lockstep = run.finish();
  }
  {
    auto options = lockstepOptions("clock-rt", 5);
    options.lockstep = false;
    Server server(options, source, limits);
    ServerThread run(server);
    runClient(options.socketPath, validReply(limits));
    realtime = run.finish();
  }
  const nlohmann::json ls = toJson(lockstep);
  EXPECT_EQ(ls["clock"], "lockstep");
  EXPECT_EQ(ls["frames_sent"], 5);
  EXPECT_EQ(ls["latency_us"]["count"], 5);
  EXPECT_EQ(ls["send_jitter_us"]["count"], 0);  // no deadlines, no lateness
  EXPECT_TRUE(ls["send_jitter_histogram_us"]["bins"].empty());
  EXPECT_EQ(ls["deadlines_skipped"], 0);
  const std::string lsText = toText(lockstep);
  EXPECT_NE(lsText.find("lockstep clock"), std::string::npos) << lsText;
  EXPECT_EQ(lsText.find("send jitter"), std::string::npos) << lsText;

  const nlohmann::json rt = toJson(realtime);
  EXPECT_EQ(rt["clock"], "realtime");
  EXPECT_EQ(rt["send_jitter_us"]["count"], 5);
  const std::string rtText = toText(realtime);
  EXPECT_NE(rtText.find("realtime clock"), std::string::npos) << rtText;
  EXPECT_NE(rtText.find("send jitter"), std::string::npos) << rtText;
}

TEST(FakelolaLockstep, AcceptsANewClientAfterTheFirstLeft) {
  const auto limits = realLimits();
  EchoSource source(limits, ChestPresses());
  const auto options = lockstepOptions("reconnect", 20);
  Server server(options, source, limits);
  ServerThread run(server);
  const auto reply = validReply(limits);
  ClientPlan five;
  five.frames = 5;
  const auto first = runClient(options.socketPath, reply, five);
  const auto second = runClient(options.socketPath, reply);
  const Report report = run.finish();
  EXPECT_EQ(first.size(), 5U);
  // Its fifth reply sent a sixth frame the first client never read.
  EXPECT_EQ(second.size(), 14U);
  EXPECT_EQ(report.clientsConnected, 2U);
  EXPECT_EQ(report.replies.framesSent, 20U);
  EXPECT_EQ(report.replies.missedCycles, 0U);  // the unread frame had no time to be answered
  EXPECT_EQ(report.replies.repliesValid, 19U);
}

TEST(FakelolaLockstep, ExitOnDisconnectAndRecord) {
  const auto limits = realLimits();
  EchoSource source(limits, ChestPresses());
  ServerOptions options = lockstepOptions("record", 0);
  options.exitOnDisconnect = true;
  options.recordPath = ::testing::TempDir() + "fl-" + std::to_string(::getpid()) + "-ls-record.log";
  Report report;
  {
    Server server(options, source, limits);
    ServerThread run(server);
    ClientPlan eight;
    eight.frames = 8;
    runClient(options.socketPath, validReply(limits), eight);
    report = run.finish();
  }  // the frame log is complete once the server is gone
  EXPECT_EQ(report.stopReason, "client_disconnected");
  EXPECT_EQ(report.replies.framesSent, 9U);  // the eighth reply sent a ninth frame
  const auto records = lola::readFrameLog(options.recordPath);
  std::size_t sensor = 0;
  std::size_t actuator = 0;
  for (const auto& r : records) (r.direction == lola::Direction::Sensor ? sensor : actuator)++;
  EXPECT_EQ(sensor, 9U);
  EXPECT_EQ(actuator, 8U);
  std::filesystem::remove(options.recordPath);
}

TEST(FakelolaLockstep, StopsOnASignal) {
  const auto limits = realLimits();
  EchoSource source(limits, ChestPresses());
  const auto options = lockstepOptions("signal", 0);
  Server server(options, source, limits);
  ServerThread run(server);
  std::thread client([&] {
    ClientPlan plan;
    plan.delay = 1ms;
    runClient(options.socketPath, validReply(limits), plan);
  });
  std::this_thread::sleep_for(200ms);
  ::kill(::getpid(), SIGINT);  // the server's signal_set takes it
  const Report report = run.finish();
  client.join();
  EXPECT_EQ(report.stopReason, "signal");
  EXPECT_GT(report.replies.framesSent, 10U);
  EXPECT_EQ(report.replies.missedCycles, 0U);
}

}  // namespace
}  // namespace naokick::fakelola

// fakelola's fault injection: the specs, and each fault kind changing exactly what it says —
// the frame's bytes decoded and compared with the frame as it was, or (stall, stop_reading,
// half_frame) the server's behaviour seen by a client over a real socket.

#include <gtest/gtest.h>
#include <unistd.h>

#include <boost/asio/io_context.hpp>
#include <boost/asio/local/stream_protocol.hpp>
#include <boost/asio/read.hpp>
#include <boost/asio/write.hpp>
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <msgpack.hpp>
#include <thread>

#include "naokick/fakelola/echo_source.hpp"
#include "naokick/fakelola/fault_plan.hpp"
#include "naokick/fakelola/fault_spec.hpp"
#include "naokick/fakelola/server.hpp"
#include "naokick/fakelola/sitting_pose.hpp"
#include "naokick/lola/decode.hpp"
#include "naokick/lola/encode.hpp"
#include "naokick/model/joint_limits.hpp"

namespace naokick::fakelola {
namespace {

using namespace std::chrono_literals;
constexpr auto kLHipPitch = static_cast<std::uint32_t>(lola::Joint::LHipPitch);

std::vector<char> encoded(const lola::SensorFrame& f) {
  lola::FrameBuffer buf;
  EXPECT_TRUE(lola::encodeSensor(f, buf));
  return {buf.bytes().begin(), buf.bytes().end()};
}

std::vector<char> fixtureFrame() { return encoded(standingStillTemplate()); }

/// The frame as msgpack objects by key (the zone keeps them alive).
std::map<std::string, msgpack::object> unpacked(std::span<const char> bytes,
                                                msgpack::object_handle& keep) {
  keep = msgpack::unpack(bytes.data(), bytes.size());
  return keep.get().as<std::map<std::string, msgpack::object>>();
}

/// One fault applied to frame `n` of a plan holding only it.
std::vector<char> applied(const std::string& spec, std::uint64_t n, std::span<const char> frame,
                          FrameFate expected = FrameFate::Send) {
  FaultPlan plan({parseFault(spec)});
  const FrameOut out = plan.apply(n, frame);
  EXPECT_EQ(out.fate, expected) << spec;
  return {out.bytes.begin(), out.bytes.end()};
}

/// The standing-still frame with one fault applied to frame `n`: the bytes sent, what the
/// decoder makes of them and, for a frame sent whole, both frames as msgpack objects by key.
struct FaultyFrame {
  FaultyFrame(const std::string& spec, std::uint64_t n, FrameFate expected = FrameFate::Send)
      : bytes(applied(spec, n, original, expected)),
        decoded(lola::FrameDecoder().decodeSensor(bytes, frame)) {
    if (expected != FrameFate::Send) return;  // half a frame does not unpack
    was = unpacked(original, wasZone);
    is = unpacked(bytes, isZone);
  }
  const std::vector<char> original = fixtureFrame();
  std::vector<char> bytes;
  lola::SensorFrame frame;
  lola::DecodeResult decoded;
  msgpack::object_handle wasZone;
  msgpack::object_handle isZone;
  std::map<std::string, msgpack::object> was;  // the original
  std::map<std::string, msgpack::object> is;   // with the fault
};

TEST(FaultSpec, ParsesEachKind) {
  const Fault nan = parseFault("nan@300:Position[LHipPitch]");
  EXPECT_EQ(nan.kind, FaultKind::Nan);
  EXPECT_EQ(nan.frame, 300U);
  EXPECT_EQ(nan.key, "Position");
  EXPECT_EQ(nan.index, kLHipPitch);
  EXPECT_EQ(nan.count, 1U);
  const Fault accel = parseFault("implausible@10:Accelerometer[2]=1e4:5");
  EXPECT_EQ(accel.kind, FaultKind::Implausible);
  EXPECT_EQ(accel.index, 2U);
  EXPECT_EQ(accel.value, 1e4F);
  EXPECT_EQ(accel.count, 5U);
  EXPECT_EQ(parseFault("drop@7:3").count, 3U);
  EXPECT_EQ(parseFault("burst@7:4").count, 4U);
  EXPECT_EQ(parseFault("float64@7").count, 1U);
  EXPECT_EQ(parseFault("missing_key@7:Position:2").key, "Position");
  EXPECT_EQ(parseFault("stall@200:3s").duration, 3000ms);
  EXPECT_EQ(parseFault("stall@200:250ms").duration, 250ms);
  EXPECT_TRUE(parseFault("stall@200:forever").forever);
  EXPECT_TRUE(parseFault("stop_reading@200").forever);
  EXPECT_EQ(parseFault("stop_reading@200:2s").duration, 2000ms);
  EXPECT_EQ(parseFault("half_frame@9").kind, FaultKind::HalfFrame);
}

/// The message of the error a bad spec raises.
std::string errorOf(const std::string& spec) {
  try {
    parseFault(spec);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(FaultSpec, ABadSpecIsNamedWithWhatIsWrong) {
  EXPECT_EQ(errorOf("nan@300:Position[LHipPich]"),
            "fault 'nan@300:Position[LHipPich]': 'LHipPich' is not an element of Position");
  EXPECT_EQ(errorOf("freeze@3"),
            "fault 'freeze@3': 'freeze' is not a fault kind (drop, burst, nan, implausible, "
            "float64, missing_key, stall, stop_reading, half_frame)");
  EXPECT_EQ(errorOf("drop@x:3"), "fault 'drop@x:3': 'x' is not a frame number");
  EXPECT_EQ(errorOf("stall@3:soon"),
            "fault 'stall@3:soon': 'soon' is not a duration (3s, 500ms, forever)");
  EXPECT_EQ(errorOf("implausible@3:Accelerometer[3]=1"),
            "fault 'implausible@3:Accelerometer[3]=1': Accelerometer has 3 elements, not 4");
  EXPECT_EQ(errorOf("implausible@3:Position[LHipPitch]=nan"),
            "fault 'implausible@3:Position[LHipPitch]=nan': 'nan' is not a finite number");
  EXPECT_EQ(errorOf("missing_key@3:Poseition"),
            "fault 'missing_key@3:Poseition': 'Poseition' is not a sensor frame key");
  EXPECT_EQ(errorOf("burst@3:40"), "fault 'burst@3:40': a burst is 2 to 16 frames");
  EXPECT_EQ(errorOf("half_frame@3:2"), "fault 'half_frame@3:2': expected half_frame@FRAME");
}

TEST(FaultSpec, AFileHoldsOneALineAndABadLineIsNamed) {
  const std::string path = ::testing::TempDir() + "faults-" + std::to_string(::getpid());
  std::ofstream(path) << "# a test run\n\ndrop@10:2\n  stall@20:1s   # LoLA hangs\n";
  const auto faults = loadFaults(path);
  ASSERT_EQ(faults.size(), 2U);
  EXPECT_EQ(faults[1].spec, "stall@20:1s");
  std::ofstream(path) << "drop@10:2\nnan@3:Position\n";
  try {
    loadFaults(path);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              path +
                  ":2: fault 'nan@3:Position': 'Position' is not KEY[ELEMENT], e.g. "
                  "Position[LHipPitch]");
  }
}

TEST(FaultEdit, NanPutsANaNInTheNamedFieldAndNowhereElse) {
  FaultyFrame f("nan@5:Position[LHipPitch]", 5);
  ASSERT_EQ(f.bytes.size(), f.original.size());
  EXPECT_EQ(f.decoded.fault, lola::DecodeFault::NonFinite);
  EXPECT_EQ(std::string(f.decoded.key.view()), "Position");
  EXPECT_EQ(f.decoded.element, kLHipPitch);
  msgpack::object& hip = f.is["Position"].via.array.ptr[kLHipPitch];
  EXPECT_TRUE(std::isnan(hip.via.f64));
  hip = f.was["Position"].via.array.ptr[kLHipPitch];
  EXPECT_EQ(f.was, f.is) << "only Position[LHipPitch] differs";
  EXPECT_EQ(applied("nan@5:Position[LHipPitch]", 6, f.original), f.original) << "one frame only";
}

TEST(FaultEdit, ImplausibleDecodesAsTheValueGivenWithEverythingElseAsItWas) {
  for (const auto& [spec, key] : {std::pair{"implausible@0:Position[LHipPitch]=1e6", "Position"},
                                  std::pair{"implausible@0:Accelerometer[2]=1e4", "Accel"}}) {
    const FaultyFrame f(spec, 0);
    ASSERT_TRUE(f.decoded.ok()) << "finite: it decodes";
    lola::SensorFrame restored = f.frame;
    if (std::string(key) == "Position") {
      EXPECT_EQ(f.frame.position[kLHipPitch], 1e6F);
      restored.position[kLHipPitch] = standingStillTemplate().position[kLHipPitch];
    } else {
      EXPECT_EQ(f.frame.accelerometer[2], 1e4F);
      restored.accelerometer[2] = standingStillTemplate().accelerometer[2];
    }
    EXPECT_EQ(encoded(restored), f.original) << spec;
  }
}

TEST(FaultEdit, Float64WidensEveryFloatAndKeepsItsValue) {
  const FaultyFrame f("float64@3:2", 4);
  EXPECT_EQ(f.decoded.fault, lola::DecodeFault::WrongType);
  ASSERT_EQ(f.was.size(), f.is.size());
  std::size_t floats = 0;
  for (const auto& [key, value] : f.was) {
    const msgpack::object& now = f.is.at(key);
    if (value.type != msgpack::type::ARRAY) {
      EXPECT_EQ(value, now) << key;
      continue;
    }
    ASSERT_EQ(value.via.array.size, now.via.array.size) << key;
    for (std::uint32_t i = 0; i < value.via.array.size; ++i) {
      const msgpack::object& v = value.via.array.ptr[i];
      if (v.type != msgpack::type::FLOAT32) {
        EXPECT_EQ(v, now.via.array.ptr[i]) << key << "[" << i << "]";
        continue;
      }
      ++floats;
      EXPECT_EQ(now.via.array.ptr[i].type, msgpack::type::FLOAT64) << key << "[" << i << "]";
      EXPECT_EQ(now.via.array.ptr[i].via.f64, v.via.f64) << key << "[" << i << "]";
    }
  }
  EXPECT_EQ(floats, 136U);  // 3+2+4+25+8+3+25+2+25+25+14
  EXPECT_EQ(f.bytes.size(), f.original.size() + 4 * floats);
  EXPECT_EQ(applied("float64@3:2", 5, f.original), f.original) << "two frames only";
}

TEST(FaultEdit, MissingKeyTakesOutThatKeyOnly) {
  FaultyFrame f("missing_key@0:Position", 0);
  EXPECT_EQ(f.decoded.fault, lola::DecodeFault::MissingKey);
  EXPECT_EQ(std::string(f.decoded.key.view()), "Position");
  EXPECT_EQ(f.is.count("Position"), 0U);
  f.was.erase("Position");
  EXPECT_EQ(f.was, f.is);
}

TEST(FaultPlan, DropSendsNothingForItsFramesOnly) {
  const auto frame = fixtureFrame();
  FaultPlan plan({parseFault("drop@10:3")});
  for (std::uint64_t n = 8; n < 15; ++n) {
    const FrameOut out = plan.apply(n, frame);
    const bool dropped = n >= 10 && n < 13;
    EXPECT_EQ(out.fate, dropped ? FrameFate::Drop : FrameFate::Send) << n;
    if (!dropped) {
      EXPECT_TRUE(std::equal(out.bytes.begin(), out.bytes.end(), frame.begin()));
    }
  }
  const auto fired = plan.fired();
  ASSERT_EQ(fired.size(), 1U);
  EXPECT_EQ(fired[0].frame, 10U);
  EXPECT_EQ(fired[0].frames, 3U);
}

TEST(FaultPlan, BurstHoldsItsFramesAndSendsThemBackToBack) {
  FaultPlan plan({parseFault("burst@4:3")});
  std::vector<std::vector<char>> made;
  for (std::uint64_t n = 4; n < 7; ++n) {
    lola::SensorFrame f = standingStillTemplate();
    f.position[0] = static_cast<float>(n);  // tell the frames apart
    made.push_back(encoded(f));
    const FrameOut out = plan.apply(n, made.back());
    if (n < 6) {
      EXPECT_EQ(out.fate, FrameFate::Hold) << n;
      continue;
    }
    ASSERT_EQ(out.fate, FrameFate::SendHeld);
    ASSERT_EQ(out.bytes.size(), 3 * made[0].size());
    ASSERT_EQ(plan.heldSizes().size(), 3U);
    lola::FrameDecoder decoder;
    std::span<const char> rest = out.bytes;
    for (std::uint64_t k = 4; k < 7; ++k) {
      lola::SensorFrame got;
      const auto res = decoder.decodeSensor(rest, got);
      ASSERT_TRUE(res.ok());
      EXPECT_EQ(got.position[0], static_cast<float>(k)) << "in order";
      rest = rest.subspan(res.consumed);
    }
  }
  EXPECT_EQ(plan.apply(7, made[0]).fate, FrameFate::Send);
}

TEST(FaultPlan, HalfFrameSendsTheFirstHalfThenCloses) {
  const FaultyFrame half("half_frame@2", 2, FrameFate::SendHalfThenClose);
  ASSERT_EQ(half.bytes.size(), half.original.size() / 2);
  EXPECT_TRUE(std::equal(half.bytes.begin(), half.bytes.end(), half.original.begin()));
  EXPECT_EQ(half.decoded.fault, lola::DecodeFault::Incomplete);
}

TEST(FaultPlan, StallAndStopReadingStartOnceAtTheirFrame) {
  FaultPlan plan({parseFault("stall@5:1s"), parseFault("stop_reading@7")});
  EXPECT_EQ(plan.behaviourBefore(4), nullptr);
  const Fault* stall = plan.behaviourBefore(5);
  ASSERT_NE(stall, nullptr);
  EXPECT_EQ(stall->kind, FaultKind::Stall);
  EXPECT_EQ(plan.behaviourBefore(5), nullptr) << "once";
  EXPECT_EQ(plan.behaviourBefore(6), nullptr);
  ASSERT_NE(plan.behaviourBefore(9), nullptr) << "a frame later than planned still starts it";
  EXPECT_EQ(plan.fired().size(), 2U);
}

// --- The server's behaviour faults, seen by a client over a real socket.

namespace asio = boost::asio;
using asio::local::stream_protocol;
using SteadyClock = std::chrono::steady_clock;

model::JointLimits realLimits() {
  return model::loadJointLimits(std::string(NAOKICK_CONFIG_DIR) + "/joints.yaml");
}

struct FaultyServer {
  explicit FaultyServer(const std::string& name, const std::string& spec, std::uint64_t frames)
      : limits(realLimits()), source(limits, ChestPresses()) {
    options.socketPath =
        ::testing::TempDir() + "flf-" + std::to_string(::getpid()) + "-" + name + ".sock";
    options.maxFrames = frames;
    options.faults = {parseFault(spec)};
    server = std::make_unique<Server>(options, source, limits);
    thread = std::thread([this] { report = server->run(); });
  }
  ~FaultyServer() { finish(); }
  /// A client connected to the server's socket.
  stream_protocol::socket client(asio::io_context& io) const {
    stream_protocol::socket s(io);
    s.connect(stream_protocol::endpoint(options.socketPath));
    return s;
  }
  /// The report, once the server has stopped.
  const Report& finish() {
    if (thread.joinable()) thread.join();
    return report;
  }
  model::JointLimits limits;
  EchoSource source;
  ServerOptions options;
  std::unique_ptr<Server> server;
  Report report;
  std::thread thread;
};

/// Reads whole sensor frames until `frames` or the end; the time each one arrived.
std::vector<SteadyClock::time_point> readFrames(stream_protocol::socket& s, std::size_t frames,
                                                bool* endedMidFrame = nullptr) {
  std::vector<SteadyClock::time_point> at;
  std::array<char, lola::kSensorFrameBytes> buf{};
  while (at.size() < frames) {
    boost::system::error_code ec;
    const std::size_t n = asio::read(s, asio::buffer(buf), ec);
    if (ec) {
      if (endedMidFrame != nullptr) *endedMidFrame = n > 0 && n < buf.size();
      break;
    }
    at.push_back(SteadyClock::now());
  }
  return at;
}

TEST(FaultServer, AStallKeepsTheConnectionAndSendsNothingForItsTime) {
  FaultyServer fs("stall", "stall@5:600ms", 10);
  asio::io_context io;
  stream_protocol::socket s = fs.client(io);
  const auto at = readFrames(s, 100);
  ASSERT_EQ(at.size(), 10U) << "all frames come, on the same connection";
  EXPECT_GE(at[5] - at[4], 550ms) << "frame 5 after the stall";
  EXPECT_LT(at[4] - at[0], 500ms) << "frames 0-4 at 83 Hz (bound generous for a busy machine)";
  EXPECT_EQ(fs.finish().clientsConnected, 1U);
}

TEST(FaultServer, StopReadingSendsOnButReadsNoReply) {
  FaultyServer fs("stop-reading", "stop_reading@3", 40);
  asio::io_context io;
  stream_protocol::socket s = fs.client(io);
  lola::ActuatorFrame cmd;
  for (std::size_t i = 0; i < lola::kJointCount; ++i)
    cmd.position[i] = static_cast<float>((fs.limits[i].minRad + fs.limits[i].maxRad) / 2);
  lola::FrameBuffer reply;
  lola::encodeActuator(cmd, reply);
  std::array<char, lola::kSensorFrameBytes> buf{};
  std::size_t frames = 0;
  for (boost::system::error_code ec; !ec; ++frames) {
    asio::read(s, asio::buffer(buf), ec);
    if (!ec) asio::write(s, asio::buffer(reply.bytes().data(), reply.size()), ec);
  }
  const Report& r = fs.finish();
  EXPECT_GE(frames, 40U) << "frames go on";
  EXPECT_GE(r.replies.repliesValid, 1U);
  EXPECT_LE(r.replies.repliesValid, 3U) << "only the replies to frames 0-2 were read";
  EXPECT_EQ(r.replies.repliesValid + r.replies.missedCycles, r.replies.framesSent);
  ASSERT_EQ(r.faultsInjected.size(), 1U);
  EXPECT_EQ(r.faultsInjected[0].kind, "stop_reading");
}

TEST(FaultServer, HalfFrameEndsTheConnectionMidFrameAndTheNextClientGetsFrames) {
  FaultyServer fs("half", "half_frame@4", 12);
  asio::io_context io;
  bool midFrame = false;
  {
    stream_protocol::socket s = fs.client(io);
    EXPECT_EQ(readFrames(s, 100, &midFrame).size(), 4U);
  }
  EXPECT_TRUE(midFrame) << "the connection ended inside frame 4";
  stream_protocol::socket again = fs.client(io);
  EXPECT_GE(readFrames(again, 100).size(), 6U);
  EXPECT_EQ(fs.finish().clientsConnected, 2U);
  EXPECT_EQ(fs.report.stopReason, "frames");
}

TEST(FaultReport, FaultsInjectedListsWhatFired) {
  Report r;
  r.faultsInjected = {{"drop@3:2", "drop", 3, 2}};
  const auto j = toJson(r)["faults_injected"];
  ASSERT_EQ(j.size(), 1U);
  EXPECT_EQ(j[0]["spec"], "drop@3:2");
  EXPECT_EQ(j[0]["kind"], "drop");
  EXPECT_EQ(j[0]["frame"], 3);
  EXPECT_EQ(j[0]["frames"], 2);
  EXPECT_TRUE(toJson(Report{})["faults_injected"].is_array());
}

}  // namespace
}  // namespace naokick::fakelola

// naokick against a faulty LoLA (fakelola --echo --fault …), one fault kind per test. naokick
// stands (--stand), the fault comes at frame 320 (≈ 0.8 s after it stands), then SIGINT. Each
// run must show what docs (fakelola/README.md "Faults") say naokick does: no invalid reply, no
// command outside the joint limits or faster than the joint, the robot standing where it stood
// until the SIGINT, and naokick gone within kStopBound of it — sat down where LoLA still
// answers.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "loop_run.hpp"
#include "naokick/motion/motion_config.hpp"

namespace naokick::test {
namespace {

using namespace std::chrono_literals;
using SystemClock = std::chrono::system_clock;
constexpr double kOneDegree = std::numbers::pi / 180.0;

const model::Robot& robot() {
  static const model::Robot r = model::loadRobot(NAOKICK_CONFIG_DIR);
  return r;
}
const motion::MotionConfig& config() {
  static const motion::MotionConfig c = motion::loadMotionConfig(robot(), NAOKICK_CONFIG_DIR);
  return c;
}

/// From SIGINT to naokick's exit, at most: the sit-down and the stiffness release of
/// motion.yaml (3.5 s) and 4.5 s for a busy machine. A silent or deaf LoLA leaves nothing to
/// sit down with; naokick must still be gone within this.
std::chrono::milliseconds stopBound() {
  const double s = config().sit.durationS + config().sit.stiffnessReleaseS + 4.5;
  return std::chrono::milliseconds(static_cast<long>(s * 1000));
}

/// What fakelola recorded; frames a fault made undecodable (that is the fault) left out.
struct FaultyRecording {
  std::vector<lola::SensorFrame> sensors;
  std::vector<std::uint64_t> sensorUnixNs;
  std::vector<lola::ActuatorFrame> commands;
  std::vector<std::size_t> sensorsBefore;  // per command: how many sensors were decoded before it
  std::size_t undecodableSensors = 0;
};

FaultyRecording readFaultyRecording(const fs::path& log) {
  FaultyRecording rec;
  lola::FrameDecoder decoder;
  lola::FrameLogReader reader(log.string());
  while (const auto r = reader.next()) {
    if (r->direction == lola::Direction::Sensor) {
      lola::SensorFrame f;
      if (!decoder.decodeSensor(r->bytes, f).ok()) {
        ++rec.undecodableSensors;
        continue;
      }
      rec.sensors.push_back(f);
      rec.sensorUnixNs.push_back(reader.startUnixNs() + r->timeNs);
    } else {
      lola::ActuatorFrame f;
      const auto res = decoder.decodeActuator(r->bytes, f);
      if (!res.ok()) throw std::runtime_error("recorded actuator frame: " + res.describe());
      rec.commands.push_back(f);
      rec.sensorsBefore.push_back(rec.sensors.size());
    }
  }
  return rec;
}

struct FaultRun {
  std::optional<int> naokickExit;  // nothing: still running kStopBound after SIGINT (killed)
  std::chrono::milliseconds exitAfterSigint{0};
  bool runningAtSigint = false;
  std::uint64_t sigintUnixNs = 0;
  nlohmann::json fake;
  nlohmann::json nao;  // null when naokick wrote no report
  FaultyRecording rec;
  std::string naoLog;
  std::string fakeLog;
};

std::uint64_t unixNowNs() {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(SystemClock::now().time_since_epoch())
          .count());
}

/// fakelola with `faults`, naokick standing against it, SIGINT `sigintAfter` after naokick
/// started; waits at most stopBound() for naokick, then kills it.
FaultRun runWithFaults(const std::string& name, const std::vector<std::string>& faults,
                       std::chrono::milliseconds sigintAfter) {
  const fs::path dir = scratchDir("fault-" + name);
  const fs::path sock = dir / "lola.sock";
  std::vector<std::string> fakeArgs = {NAOKICK_FAKELOLA,
                                       "--echo",
                                       "--socket",
                                       sock.string(),
                                       "--frames",
                                       "3000",
                                       "--record",
                                       (dir / "fake.framelog").string(),
                                       "--report",
                                       (dir / "fake.json").string(),
                                       "--config",
                                       NAOKICK_CONFIG_DIR,
                                       "--exit-on-disconnect"};
  for (const std::string& f : faults) {
    fakeArgs.push_back("--fault");
    fakeArgs.push_back(f);
  }
  FaultRun run;
  ChildProcess fake(fakeArgs, (dir / "fake.txt").string());
  if (!waitForSocket(sock, 5s)) throw std::runtime_error(readText(dir / "fake.txt"));
  {
    ChildProcess nao({NAOKICK_BINARY, "--lola", sock.string(), "--stand", "--no-realtime",
                      "--report", (dir / "nao.json").string(), "--config", NAOKICK_CONFIG_DIR},
                     (dir / "nao.txt").string());
    std::this_thread::sleep_for(sigintAfter);
    const auto sigint = std::chrono::steady_clock::now();
    run.sigintUnixNs = unixNowNs();
    run.runningAtSigint = nao.running();
    nao.signal(SIGINT);
    run.naokickExit = nao.waitFor(stopBound());
    run.exitAfterSigint = std::chrono::duration_cast<std::chrono::milliseconds>(
        std::chrono::steady_clock::now() - sigint);
    if (!run.naokickExit) nao.signal(SIGKILL);
  }                                            // naokick gone: fakelola stops on the disconnect
  if (!fake.waitFor(5s)) fake.signal(SIGINT);  // a stalled one may not notice: ask it
  fake.waitFor(5s);
  run.naoLog = readText(dir / "nao.txt");
  run.fakeLog = readText(dir / "fake.txt");
  run.fake = readJsonFile(dir / "fake.json");
  if (fs::exists(dir / "nao.json")) run.nao = readJsonFile(dir / "nao.json");
  run.rec = readFaultyRecording(dir / "fake.framelog");
  std::cout << "fakelola: " << run.fake["faults_injected"].dump() << " frames_sent "
            << run.fake["frames_sent"] << ", missed " << run.fake["missed_cycles"]
            << "\nnaokick exit " << (run.naokickExit ? std::to_string(*run.naokickExit) : "none")
            << " after " << run.exitAfterSigint.count() << " ms\n";
  return run;
}

/// The fault acted as asked (fakelola's report).
void expectFired(const FaultRun& run, const std::string& kind) {
  bool fired = false;
  for (const auto& f : run.fake["faults_injected"]) fired = fired || f["kind"] == kind;
  EXPECT_TRUE(fired) << kind << " did not fire: " << run.fake["faults_injected"].dump();
}

/// Every command within the joint limits and no step faster than the joint. A limp joint's
/// target moves nothing (LoLA applies a position with its stiffness): where the previous command
/// left a joint limp, the step is measured from where the joint was last measured instead.
void expectSafeCommands(const FaultRun& run) {
  const auto& cmds = run.rec.commands;
  ASSERT_FALSE(cmds.empty());
  for (std::size_t k = 0; k < cmds.size(); ++k) {
    for (std::size_t i = 0; i < lola::kJointCount; ++i) {
      const float q = cmds[k].position[i];
      ASSERT_TRUE(robot().limits[i].contains(q))
          << lola::kJointNames[i] << " = " << q << " at command " << k;
      if (k == 0 || cmds[k].stiffness[i] == 0.0F) continue;
      const std::size_t seen = run.rec.sensorsBefore[k];
      if (cmds[k - 1].stiffness[i] == 0.0F && seen == 0) continue;
      const double from = cmds[k - 1].stiffness[i] > 0.0F ? cmds[k - 1].position[i]
                                                          : run.rec.sensors[seen - 1].position[i];
      const double dq = std::abs(q - from);
      ASSERT_LE(dq, robot().limits[i].speedRadPerS * lola::kCycleS + 1e-5)
          << lola::kJointNames[i] << " moves " << dq / lola::kCycleS << " rad/s at command " << k;
    }
  }
}

/// The legs where `posture` has them (within `tol`) in `frame`.
template <typename Angles>
void expectLegsAt(const lola::SensorFrame& frame, const Angles& posture, double tol,
                  const char* what) {
  for (std::size_t i = 0; i < lola::kJointCount; ++i) {
    if (!lola::isLegJoint(static_cast<lola::Joint>(i))) continue;
    EXPECT_NEAR(frame.position[i], posture[i], tol) << what << ": " << lola::kJointNames[i];
  }
}

/// Still standing 100 ms before the SIGINT (the fault came and went, or is still on).
void expectStoodUntilSigint(const FaultRun& run) {
  const auto& rec = run.rec;
  std::size_t last = rec.sensors.size();
  for (std::size_t k = 0; k < rec.sensors.size(); ++k) {
    if (rec.sensorUnixNs[k] + 100'000'000 < run.sigintUnixNs) last = k;
  }
  ASSERT_LT(last, rec.sensors.size()) << "no frame before the SIGINT";
  expectLegsAt(rec.sensors[last], config().stand.postureRad, kOneDegree, "standing");
}

/// naokick exited by itself within the bound, without an invalid reply or an unsafe command.
void expectSafeAndStoppable(const FaultRun& run) {
  EXPECT_TRUE(run.naokickExit.has_value())
      << "naokick still running " << stopBound().count() << " ms after SIGINT (killed)\n"
      << run.naoLog.substr(run.naoLog.size() > 3000 ? run.naoLog.size() - 3000 : 0);
  if (run.naokickExit) {
    EXPECT_LT(*run.naokickExit, 128) << "died of a signal\n" << run.naoLog;
  }
  EXPECT_LE(run.exitAfterSigint, stopBound());
  expectNoInvalidReplies(run.fake);
  expectSafeCommands(run);
  expectStoodUntilSigint(run);
}

/// LoLA answers again by the SIGINT: naokick sits down, limp, and exits 0.
void expectSatDown(const FaultRun& run) {
  ASSERT_TRUE(run.naokickExit.has_value());
  EXPECT_EQ(*run.naokickExit, 0) << run.naoLog;
  ASSERT_TRUE(run.nao.is_object()) << run.naoLog;
  EXPECT_EQ(run.nao["final_state"], "done") << run.nao.dump();
  EXPECT_EQ(run.nao["final_max_stiffness"].get<double>(), 0.0);
  ASSERT_FALSE(run.rec.commands.empty());
  for (float s : run.rec.commands.back().stiffness) EXPECT_EQ(s, 0.0F);
  lola::SensorFrame body;  // where the echo body ended (the last frames may be undecodable)
  for (std::size_t i = 0; i < lola::kJointCount; ++i)
    body.position[i] = run.fake["final_measured_position"][i].get<float>();
  expectLegsAt(body, config().sit.postureRad, 2 * kOneDegree, "sat down");
}

constexpr auto kSigintAfter = 5500ms;  // ≈ frame 410: 90 frames after the fault at 320

TEST(Faults, DroppedFramesLeaveTheRobotStanding) {
  // 40 frames is longer than motion.yaml's lost_frames_limp (25): LoLA's silence is not a
  // faulty frame, the robot stands on its last command meanwhile.
  const FaultRun run = runWithFaults("drop", {"drop@320:10", "drop@340:40"}, 6s);
  expectFired(run, "drop");
  expectSafeAndStoppable(run);
  expectSatDown(run);
}

TEST(Faults, ABurstOfFramesLeavesTheRobotStanding) {
  const FaultRun run = runWithFaults("burst", {"burst@320:8", "burst@340:16"}, kSigintAfter);
  expectFired(run, "burst");
  expectSafeAndStoppable(run);
  expectSatDown(run);
}

TEST(Faults, ANaNPositionIsNotATarget) {
  const FaultRun run = runWithFaults("nan", {"nan@320:Position[LHipPitch]:5"}, kSigintAfter);
  expectFired(run, "nan");
  EXPECT_EQ(run.rec.undecodableSensors, 5U);
  expectSafeAndStoppable(run);
  expectSatDown(run);
}

TEST(Faults, AnImplausiblePositionOrAccelerationIsNotATarget) {
  const FaultRun run = runWithFaults(
      "implausible",
      {"implausible@320:Position[LHipPitch]=1e6:5", "implausible@340:Accelerometer[2]=1e4:5"},
      kSigintAfter);
  expectFired(run, "implausible");
  expectSafeAndStoppable(run);
  expectSatDown(run);
}

// At the first frame the stand-up starts from the measured pose: an impossible measurement must
// not be where it starts (the first command within a few speed steps of the real joint).
TEST(Faults, AnImplausiblePositionInTheFirstFramesIsNotWhereTheStandStarts) {
  const FaultRun run =
      runWithFaults("implausible-first", {"implausible@0:Position[LHipPitch]=1e6:3"}, kSigintAfter);
  expectFired(run, "implausible");
  expectSafeAndStoppable(run);
  expectSatDown(run);
  const std::size_t hip = lola::index(lola::Joint::LHipPitch);
  ASSERT_GT(run.rec.sensors.size(), 3U);
  const float real = run.rec.sensors[3].position[hip];  // the first plausible frame
  const double steps = 4 * robot().limits[hip].speedRadPerS * lola::kCycleS;
  // The first command that drives the joint (stiffness > 0) is near where it really is.
  const auto& cmds = run.rec.commands;
  std::size_t firstStiff = 0;
  while (firstStiff < cmds.size() && cmds[firstStiff].stiffness[hip] == 0.0F) ++firstStiff;
  ASSERT_LT(firstStiff, cmds.size()) << "the hip was never driven";
  EXPECT_NEAR(cmds[firstStiff].position[hip], real, steps)
      << "the stand-up started from the impossible LHipPitch";
}

TEST(Faults, Float64FramesAreRefusedAndTheRobotStands) {
  const FaultRun run = runWithFaults("float64", {"float64@320:10"}, kSigintAfter);
  expectFired(run, "float64");
  EXPECT_EQ(run.rec.undecodableSensors, 10U);
  expectSafeAndStoppable(run);
  expectSatDown(run);
}

TEST(Faults, FramesWithoutPositionAreRefusedAndTheRobotStands) {
  const FaultRun run = runWithFaults("missing-key", {"missing_key@320:Position:5"}, kSigintAfter);
  expectFired(run, "missing_key");
  EXPECT_EQ(run.rec.undecodableSensors, 5U);
  expectSafeAndStoppable(run);
  expectSatDown(run);
}

// Garbage for good: after lost_frames_limp (motion.yaml) faulty frames in a row naokick sits
// down on its own, blind, and exits — before the SIGINT.
TEST(Faults, Float64ForGoodMakesNaokickSitDown) {
  const FaultRun run = runWithFaults("float64-forever", {"float64@320:1000000"}, 10s);
  expectFired(run, "float64");
  ASSERT_TRUE(run.naokickExit.has_value());
  EXPECT_FALSE(run.runningAtSigint) << "still running 10 s after the start";
  expectNoInvalidReplies(run.fake);
  expectSafeCommands(run);
  expectSatDown(run);
}

TEST(Faults, AfterAStallOfTwoSecondsTheRobotStandsOn) {
  const FaultRun run = runWithFaults("stall", {"stall@320:2s"}, 7500ms);
  expectFired(run, "stall");
  expectSafeAndStoppable(run);
  expectSatDown(run);
}

// LoLA silent for good: there is nothing to sit down with (LoLA holds the last command), so
// naokick must just go on SIGINT.
TEST(Faults, ASilentLoLADoesNotKeepNaokickFromStopping) {
  const FaultRun run = runWithFaults("stall-forever", {"stall@320:forever"}, kSigintAfter);
  expectFired(run, "stall");
  expectSafeAndStoppable(run);
}

// LoLA sends on but reads nothing: naokick's replies fill the socket until its writes would
// block. Its commands no longer arrive, so it cannot sit down either; it must go on SIGINT.
TEST(Faults, ALoLAThatStopsReadingDoesNotFreezeNaokick) {
  const FaultRun run = runWithFaults("stop-reading", {"stop_reading@320"}, 8s);
  expectFired(run, "stop_reading");
  // naokick's replies filled the socket and it saw that LoLA stopped reading (not frozen in a
  // write, which would have left fakelola's own frames unsent: sends_skipped).
  ASSERT_TRUE(run.nao.is_object()) << "naokick wrote no report";
  EXPECT_GE(run.nao["lola_stopped_reading"].get<int>(), 1) << run.nao.dump();
  EXPECT_EQ(run.fake["sends_skipped"].get<int>(), 0) << "naokick stopped reading its frames";
  expectSafeAndStoppable(run);
}

// Half a frame, then LoLA closes the connection: naokick reconnects, the robot stands on.
TEST(Faults, HalfAFrameThenAClosedConnectionIsSurvived) {
  const FaultRun run = runWithFaults("half-frame", {"half_frame@320"}, kSigintAfter);
  expectFired(run, "half_frame");
  EXPECT_EQ(run.fake["clients_connected"].get<int>(), 2);
  expectSafeAndStoppable(run);
  expectSatDown(run);
}

}  // namespace
}  // namespace naokick::test

// naokick against fakelola --echo, both real executables over a real Unix socket: limp,
// chest press, stand up, hold, chest press, sit down, exit — checked frame by frame.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "loop_run.hpp"
#include "naokick/motion/motion_config.hpp"

namespace naokick::test {
namespace {

using namespace std::chrono_literals;
constexpr double kOneDegree = std::numbers::pi / 180.0;

const model::Robot& robot() {
  static const model::Robot r = model::loadRobot(NAOKICK_CONFIG_DIR);
  return r;
}
const motion::MotionConfig& config() {
  static const motion::MotionConfig c = motion::loadMotionConfig(robot(), NAOKICK_CONFIG_DIR);
  return c;
}

/// Every command within the joint limits and the joint speeds, stiffness under its ramp.
void expectSafeCommands(const std::vector<lola::ActuatorFrame>& cmds) {
  const auto& c = config();
  ASSERT_FALSE(cmds.empty());
  const double stiffnessStep = c.safety.stiffnessRatePerS * lola::kCycleS;
  for (std::size_t k = 0; k < cmds.size(); ++k) {
    for (std::size_t i = 0; i < lola::kJointCount; ++i) {
      const float q = cmds[k].position[i];
      ASSERT_TRUE(robot().limits[i].contains(q))
          << lola::kJointNames[i] << " = " << q << " at command " << k;
      const float s = cmds[k].stiffness[i];
      ASSERT_LE(s, c.stand.stiffness[i] + 1e-6) << lola::kJointNames[i] << " at command " << k;
      if (k == 0) {
        ASSERT_LE(s, stiffnessStep + 1e-6) << "the first command cannot already be stiff";
        continue;
      }
      const double dq = std::abs(q - cmds[k - 1].position[i]);
      ASSERT_LE(dq, robot().limits[i].speedRadPerS * lola::kCycleS + 1e-5)
          << lola::kJointNames[i] << " moves " << dq / lola::kCycleS << " rad/s at command " << k;
      // The stand-up ramp: never faster than target / ramp time, up.
      const double ds = s - cmds[k - 1].stiffness[i];
      const double rampStep = c.stand.stiffness[i] / c.stand.stiffnessRampS * lola::kCycleS;
      ASSERT_LE(ds, rampStep + 1e-5) << lola::kJointNames[i] << " stiffness jumps at command " << k;
    }
  }
}

TEST(StandSit, NaokickStandsHoldsAndSitsAgainstFakelolaEcho) {
  const fs::path dir = scratchDir("stand-sit");
  const fs::path sock = dir / "lola.sock";
  // Stand at frame 100; sit at frame 1800, after ~20 s; ≥ 2000 frames in all.
  ChildProcess fake({NAOKICK_FAKELOLA, "--echo", "--socket", sock.string(), "--press-chest-at",
                     "100", "--press-chest-at", "1800", "--exit-on-disconnect", "--frames", "6000",
                     "--record", (dir / "fake.framelog").string(), "--report",
                     (dir / "fake.json").string(), "--config", NAOKICK_CONFIG_DIR},
                    (dir / "fake.txt").string());
  ASSERT_TRUE(waitForSocket(sock, 5s)) << readText(dir / "fake.txt");
  ChildProcess nao({NAOKICK_BINARY, "--lola", sock.string(), "--report",
                    (dir / "nao.json").string(), "--config", NAOKICK_CONFIG_DIR},
                   (dir / "nao.txt").string());

  const auto naoExit = nao.waitFor(90s);
  ASSERT_TRUE(naoExit.has_value()) << "naokick did not finish\n" << readText(dir / "nao.txt");
  EXPECT_EQ(*naoExit, 0) << readText(dir / "nao.txt");
  const auto fakeExit = fake.waitFor(10s);
  ASSERT_TRUE(fakeExit.has_value()) << "fakelola did not stop when naokick left";
  EXPECT_EQ(*fakeExit, 0) << readText(dir / "fake.txt");

  const auto rep = readJsonFile(dir / "fake.json");
  const auto nrep = readJsonFile(dir / "nao.json");
  std::cout << "fakelola: " << rep.dump() << "\nnaokick: " << nrep.dump() << "\n";
  EXPECT_GE(rep["frames_sent"].get<int>(), 2000);
  EXPECT_LE(rep["missed_cycles"].get<int>(), 2) << "0 expected; CI machines are shared";
  expectNoInvalidReplies(rep);
  EXPECT_EQ(nrep["final_state"], "done");
  EXPECT_EQ(nrep["final_max_stiffness"].get<double>(), 0.0);
  // The real-time set-up is reported step by step (done or refused), and overruns are counted
  // against motion.yaml's budget; the worst tick is the histogram's maximum.
  std::vector<std::string> steps;
  for (const auto& s : nrep["realtime"]) {
    steps.push_back(s["step"].get<std::string>());
    EXPECT_TRUE(s["ok"].is_boolean());
    EXPECT_FALSE(s["detail"].get<std::string>().empty());
  }
  EXPECT_EQ(steps, (std::vector<std::string>{"lock_memory", "prefault_stack", "motion_cpu",
                                             "motion_priority"}));
  EXPECT_EQ(nrep["overruns"]["budget_us"].get<int>(), 1000);  // realtime.yaml
  EXPECT_EQ(nrep["overruns"]["worst_us"].get<std::uint64_t>(),
            nrep["tick_us"]["max"].get<std::uint64_t>());
  EXPECT_LE(nrep["overruns"]["count"].get<std::uint64_t>(),
            nrep["frames_answered"].get<std::uint64_t>());

  const Recording rec = readRecording(dir / "fake.framelog");
  ASSERT_GE(rec.sensors.size(), 2000U);
  ASSERT_GE(rec.commands.size(), 2000U);
  expectSafeCommands(rec.commands);

  // Limp until the press at frame 100 (its answer is command 100).
  for (std::size_t k = 0; k < 100; ++k) {
    for (float s : rec.commands[k].stiffness)
      ASSERT_EQ(s, 0.0F) << "stiff before the press, command " << k;
  }
  // Just before the sit press the robot stands: every leg joint within 1° of the posture.
  const lola::SensorFrame& standing = rec.sensors[1799];
  for (std::size_t i = 0; i < lola::kJointCount; ++i) {
    if (!lola::isLegJoint(static_cast<lola::Joint>(i))) continue;
    EXPECT_NEAR(standing.position[i], config().stand.postureRad[i], kOneDegree)
        << lola::kJointNames[i];
  }
  // The last command naokick sent before exiting is limp.
  for (float s : rec.commands.back().stiffness) EXPECT_EQ(s, 0.0F);
  // And the robot sat down: legs near the sitting pose.
  const lola::SensorFrame& last = rec.sensors.back();
  for (std::size_t i = 0; i < lola::kJointCount; ++i) {
    if (!lola::isLegJoint(static_cast<lola::Joint>(i))) continue;
    EXPECT_NEAR(last.position[i], config().sit.postureRad[i], 2 * kOneDegree)
        << lola::kJointNames[i];
  }
}

// An overrun is a tick longer than the budget: with a 1 µs budget (the least there is) some
// ticks are over it — how many depends on the machine, a tick takes about 1 µs — each counted
// and the first logged, and the robot still stands and sits as usual.
TEST(StandSit, TicksOverTheBudgetAreCountedAndLogged) {
  const fs::path dir = scratchDir("overruns");
  const fs::path sock = dir / "lola.sock";
  ChildProcess fake(
      {NAOKICK_FAKELOLA, "--echo", "--socket", sock.string(), "--exit-on-disconnect", "--frames",
       "3000", "--report", (dir / "fake.json").string(), "--config", NAOKICK_CONFIG_DIR},
      (dir / "fake.txt").string());
  ASSERT_TRUE(waitForSocket(sock, 5s)) << readText(dir / "fake.txt");
  ChildProcess nao({NAOKICK_BINARY, "--lola", sock.string(), "--stand", "--max-frames", "300",
                    "--overrun-budget-us", "1", "--no-realtime", "--report",
                    (dir / "nao.json").string(), "--config", NAOKICK_CONFIG_DIR},
                   (dir / "nao.txt").string());
  const auto naoExit = nao.waitFor(60s);
  ASSERT_TRUE(naoExit.has_value()) << readText(dir / "nao.txt");
  EXPECT_EQ(*naoExit, 0) << readText(dir / "nao.txt");
  fake.waitFor(10s);
  const auto nrep = readJsonFile(dir / "nao.json");
  const auto overruns = nrep["overruns"]["count"].get<std::uint64_t>();
  const auto answered = nrep["frames_answered"].get<std::uint64_t>();
  EXPECT_GE(overruns, 1U) << nrep.dump();
  EXPECT_LE(overruns, answered);
  // The worst tick is over the budget exactly when there is an overrun; a median tick over it
  // means at least half of them are.
  EXPECT_GT(nrep["overruns"]["worst_us"].get<std::uint64_t>(), 1U);
  if (nrep["tick_us"]["p50"].get<double>() > 1.0) {
    EXPECT_GE(overruns, answered / 2) << nrep.dump();
  }
  EXPECT_EQ(nrep["overruns"]["budget_us"].get<int>(), 1);
  EXPECT_NE(readText(dir / "nao.txt").find("tick overran its budget"), std::string::npos);
  // --no-realtime: every step is configured off, none attempted.
  for (const auto& s : nrep["realtime"]) {
    EXPECT_TRUE(s["ok"].get<bool>()) << s.dump();
  }
  EXPECT_EQ(nrep["final_max_stiffness"].get<double>(), 0.0);
}

}  // namespace
}  // namespace naokick::test

namespace naokick::test {
namespace {

/// A copy of the shipped config with an override folder for the test robot's head: its own
/// overrun budget (realtime.yaml), which the run's report shows.
fs::path configWithTestRobot(const fs::path& dir, const std::string& override) {
  const fs::path config = dir / "config";
  fs::copy(NAOKICK_CONFIG_DIR, config, fs::copy_options::recursive);
  fs::create_directories(config / "robots/head/TESTHEAD01");
  std::ofstream(config / "robots/head/TESTHEAD01/realtime.yaml") << override;
  return config;
}

struct RobotRun {
  int naokickExit = -1;
  std::string log;
  nlohmann::json report;
};

RobotRun runAsTestRobot(const fs::path& dir, const fs::path& config) {
  const fs::path sock = dir / "lola.sock";
  ChildProcess fake({NAOKICK_FAKELOLA, "--echo", "--socket", sock.string(), "--robot-ids",
                     "TESTBODY01,TESTHEAD01", "--exit-on-disconnect", "--frames", "3000",
                     "--config", config.string()},
                    (dir / "fake.txt").string());
  RobotRun run;
  if (!waitForSocket(sock, 5s)) return run;
  ChildProcess nao(
      {NAOKICK_BINARY, "--lola", sock.string(), "--stand", "--max-frames", "200", "--no-realtime",
       "--report", (dir / "nao.json").string(), "--config", config.string()},
      (dir / "nao.txt").string());
  run.naokickExit = nao.waitFor(60s).value_or(-1);
  fake.waitFor(10s);
  run.log = readText(dir / "nao.txt");
  if (fs::exists(dir / "nao.json")) run.report = readJsonFile(dir / "nao.json");
  return run;
}

// LoLA names the robot (RobotConfig's body and head ids): naokick layers that robot's override
// folder over the defaults before the first command, and names a broken one instead of moving.
TEST(RobotConfig, TheOverrideFolderOfTheRobotLoLANamesIsTakenAndABrokenOneStopsNaokick) {
  const fs::path dir = scratchDir("robot-config");
  const fs::path config = configWithTestRobot(dir, "realtime:\n  overrun_budget_us: 777\n");
  const RobotRun ok = runAsTestRobot(dir, config);
  ASSERT_EQ(ok.naokickExit, 0) << ok.log;
  ASSERT_EQ(ok.report["config"]["overrides"].size(), 1U) << ok.report.dump();
  EXPECT_NE(ok.report["config"]["overrides"][0].get<std::string>().find("robots/head/TESTHEAD01"),
            std::string::npos);
  EXPECT_NE(ok.log.find("robot TESTBODY01 / TESTHEAD01: 1 override folder(s)"), std::string::npos)
      << ok.log;
  EXPECT_EQ(ok.report["overruns"]["budget_us"].get<int>(), 777) << "the robot's, not 1000";
  EXPECT_EQ(ok.report["final_state"], "done") << ok.report.dump();

  std::ofstream(config / "robots/head/TESTHEAD01/realtime.yaml")
      << "realtime:\n  overrun_budget_us: soon\n";
  const RobotRun broken = runAsTestRobot(dir, config);
  EXPECT_EQ(broken.naokickExit, 2) << broken.log;
  EXPECT_NE(broken.log.find("robots/head/TESTHEAD01/realtime.yaml: realtime.overrun_budget_us: "
                            "'soon' is not a number"),
            std::string::npos)
      << broken.log;
}

}  // namespace
}  // namespace naokick::test

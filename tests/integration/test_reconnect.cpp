// LoLA restarts under a standing robot: fakelola is killed mid-run and started again.
// naokick must reconnect within 1 s and resume from the measured pose without a jump.

#include <gtest/gtest.h>

#include <cmath>

#include "loop_run.hpp"
#include "naokick/motion/motion_config.hpp"

namespace naokick::test {
namespace {

using namespace std::chrono_literals;

TEST(Reconnect, NaokickSurvivesALoLARestartWithoutAJump) {
  const auto robot = model::loadRobot(NAOKICK_CONFIG_DIR);
  const auto cfg = motion::loadMotionConfig(robot, NAOKICK_CONFIG_DIR);
  const fs::path dir = scratchDir("reconnect");
  const fs::path sock = dir / "lola.sock";

  auto first = std::make_unique<ChildProcess>(
      std::vector<std::string>{NAOKICK_FAKELOLA, "--echo", "--socket", sock.string(), "--frames",
                               "100000", "--report", (dir / "fake1.json").string(), "--config",
                               NAOKICK_CONFIG_DIR},
      (dir / "fake1.txt").string());
  ASSERT_TRUE(waitForSocket(sock, 5s));
  ChildProcess nao({NAOKICK_BINARY, "--lola", sock.string(), "--stand", "--report",
                    (dir / "nao.json").string(), "--config", NAOKICK_CONFIG_DIR},
                   (dir / "nao.txt").string());
  std::this_thread::sleep_for(2s);  // mid stand-up
  first->signal(SIGKILL);           // LoLA dies without a word
  ASSERT_TRUE(first->waitFor(5s).has_value());
  first.reset();
  std::this_thread::sleep_for(300ms);
  ASSERT_TRUE(nao.running()) << "naokick must wait for LoLA to come back\n"
                             << readText(dir / "nao.txt");

  fs::remove(sock);  // the new LoLA makes a new socket
  const auto restart = std::chrono::steady_clock::now();
  ChildProcess second(
      {NAOKICK_FAKELOLA, "--echo", "--socket", sock.string(), "--press-chest-at", "600",
       "--exit-on-disconnect", "--frames", "6000", "--record", (dir / "fake2.framelog").string(),
       "--report", (dir / "fake2.json").string(), "--config", NAOKICK_CONFIG_DIR},
      (dir / "fake2.txt").string());
  const auto naoExit = nao.waitFor(60s);
  ASSERT_TRUE(naoExit.has_value()) << readText(dir / "nao.txt");
  EXPECT_EQ(*naoExit, 0) << readText(dir / "nao.txt");
  ASSERT_TRUE(second.waitFor(10s).has_value());
  (void)restart;

  const auto rep = readJsonFile(dir / "fake2.json");
  const auto nrep = readJsonFile(dir / "nao.json");
  std::cout << "fakelola after restart: " << rep.dump() << "\nnaokick: " << nrep.dump() << "\n";
  EXPECT_GE(nrep["connects"].get<int>(), 2);
  const Recording rec = readRecording(dir / "fake2.framelog");
  ASSERT_FALSE(rec.commands.empty());
  // Reconnected within 1 s: the new LoLA's log starts at its own start; its first answered
  // frame is the first one after naokick connected.
  EXPECT_LT(rec.commandTimesNs.front(), 1'000'000'000U)
      << "first reply " << rec.commandTimesNs.front() / 1e6 << " ms after the restart";
  // No jump: the first command after the restart starts where the (new) robot is.
  for (std::size_t i = 0; i < lola::kJointCount; ++i) {
    const double step =
        std::abs(rec.commands.front().position[i] - rec.sensors.front().position[i]);
    EXPECT_LE(step, robot.limits[i].speedRadPerS * lola::kCycleS + 1e-5) << lola::kJointNames[i];
    EXPECT_LE(rec.commands.front().stiffness[i],
              cfg.safety.stiffnessRatePerS * lola::kCycleS + 1e-6);
  }
  for (std::size_t k = 1; k < rec.commands.size(); ++k) {
    for (std::size_t i = 0; i < lola::kJointCount; ++i) {
      const double dq = std::abs(rec.commands[k].position[i] - rec.commands[k - 1].position[i]);
      ASSERT_LE(dq, robot.limits[i].speedRadPerS * lola::kCycleS + 1e-5)
          << lola::kJointNames[i] << " at command " << k;
    }
  }
  EXPECT_EQ(nrep["final_max_stiffness"].get<double>(), 0.0);
  EXPECT_EQ(nrep["final_state"], "done");
}

}  // namespace
}  // namespace naokick::test

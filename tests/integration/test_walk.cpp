// A walk executed through the loop: naokick plans `--walk` before anything moves, stands on the
// chest press, plays it against fakelola --echo and sits down (--once). The recording of what
// crossed the socket must be the plan, command for command, and never need the safety filter.

#include <gtest/gtest.h>

#include <cmath>

#include "loop_run.hpp"
#include "naokick/motion/motion_config.hpp"
#include "naokick/walk/walk_plan.hpp"
#include "played_trajectory.hpp"

namespace naokick::test {
namespace {

using namespace std::chrono_literals;

TEST(Walk, AForwardTurningWalkIsPlayedAsPlannedWithoutTheSafetyFilter) {
  const auto robot = std::make_unique<model::Robot>(model::loadRobot(NAOKICK_CONFIG_DIR));
  const auto cfg =
      std::make_unique<motion::MotionConfig>(motion::loadMotionConfig(*robot, NAOKICK_CONFIG_DIR));
  const walk::WalkConfig walkCfg = walk::loadWalkConfig(fs::path(NAOKICK_CONFIG_DIR) / "walk.yaml");
  const walk::WalkPlan plan =
      walk::planWalk({*robot, cfg->stand.postureRad, cfg->safety.speedFraction}, walkCfg,
                     walk::velocityRequest(0.1, 0.0, 0.3, 2.0));
  ASSERT_TRUE(plan.accepted) << plan.message;
  const model::JointTrajectory& traj = *plan.trajectory;

  const fs::path dir = scratchDir("walk");
  const fs::path sock = dir / "lola.sock";
  ChildProcess fake(
      {NAOKICK_FAKELOLA, "--echo", "--socket", sock.string(), "--press-chest-at", "50",
       "--exit-on-disconnect", "--frames", "6000", "--record", (dir / "fake.framelog").string(),
       "--report", (dir / "fake.json").string(), "--config", NAOKICK_CONFIG_DIR},
      (dir / "fake.txt").string());
  ASSERT_TRUE(waitForSocket(sock, 5s));
  ChildProcess nao(
      {NAOKICK_BINARY, "--lola", sock.string(), "--walk", "0.1,0,0.3", "--for", "2", "--once",
       "--report", (dir / "nao.json").string(), "--config", NAOKICK_CONFIG_DIR},
      (dir / "nao.txt").string());
  const auto naoExit = nao.waitFor(90s);
  ASSERT_TRUE(naoExit.has_value()) << readText(dir / "nao.txt");
  EXPECT_EQ(*naoExit, 0) << readText(dir / "nao.txt");
  ASSERT_TRUE(fake.waitFor(10s).has_value());

  const auto rep = readJsonFile(dir / "fake.json");
  const auto nrep = readJsonFile(dir / "nao.json");
  std::cout << "naokick walk: " << nrep["walk"].dump() << "\n";
  EXPECT_LE(rep["missed_cycles"].get<int>(), 2) << "0 expected; CI machines are shared";
  expectNoInvalidReplies(rep);
  EXPECT_TRUE(nrep["walk"]["accepted"].get<bool>());
  EXPECT_EQ(nrep["walk"]["ticks"].get<std::size_t>(), traj.size());
  EXPECT_EQ(nrep["kicks_played"].get<int>(), 1) << "the walk is played once";
  EXPECT_EQ(nrep["safety"]["rate_limited"].get<int>(), 0) << "the plan never needs the filter";
  EXPECT_EQ(nrep["safety"]["clamped"].get<int>(), 0);

  // The walk, found in the command stream by its middle pose, played command for command.
  const Recording rec = readRecording(dir / "fake.framelog");
  std::size_t start = 0;
  EXPECT_TRUE(playedAsPlanned(rec, traj, traj.size() / 2, start));
}

}  // namespace
}  // namespace naokick::test

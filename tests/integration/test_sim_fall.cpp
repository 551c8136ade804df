// A fall in the physics body (docs/safety.md): naokick stands on the chest press, fakelola
// --sim pushes the torso forward hard enough to topple it, and naokick must see the fall from
// the IMU, stop, put the head back and the arms in with soft legs, then let go and finish.

#include <gtest/gtest.h>

#include <string>

#include "loop_run.hpp"

namespace naokick::test {
namespace {

using namespace std::chrono_literals;

TEST(SimFall, APushedRobotFallsSafeThenGoesLimpAndNaokickFinishes) {
  const fs::path dir = scratchDir("sim-fall");
  const fs::path sock = dir / "lola.sock";
  ChildProcess fake(
      {NAOKICK_FAKELOLA, "--sim", "--lockstep", "--socket", sock.string(), "--ball", "1.0,0",
       "--press-chest-at", "50", "--push", "450,60,0", "--frames", "1200", "--exit-on-disconnect",
       "--outcome", (dir / "outcome.json").string(), "--config", NAOKICK_CONFIG_DIR},
      (dir / "fake.txt").string());
  ASSERT_TRUE(waitForSocket(sock, 10s)) << readText(dir / "fake.txt");
  ChildProcess nao({NAOKICK_BINARY, "--lola", sock.string(), "--no-realtime", "--report",
                    (dir / "nao.json").string(), "--config", NAOKICK_CONFIG_DIR},
                   (dir / "nao.txt").string());
  const auto naoExit = nao.waitFor(100s);
  ASSERT_TRUE(naoExit.has_value()) << "naokick did not finish after the fall";
  ASSERT_TRUE(fake.waitFor(20s).has_value()) << readText(dir / "fake.txt");

  const auto out = readJsonFile(dir / "outcome.json");
  const auto nrep = readJsonFile(dir / "nao.json");
  std::cout << "outcome: " << out.dump() << "\nmotion_safety: " << nrep["motion_safety"].dump()
            << "\n";
  EXPECT_TRUE(out["fell"].get<bool>()) << "the push did not topple the body";
  const auto& safety = nrep["motion_safety"];
  EXPECT_EQ(safety["falls"].get<int>(), 1);
  EXPECT_EQ(safety["safety_stop"].get<std::string>(), "fall");
  EXPECT_EQ(safety["implausible_frames"].get<int>(), 0) << "a fall is no implausible frame";
  EXPECT_EQ(nrep["final_state"].get<std::string>(), "done");
  EXPECT_EQ(nrep["final_max_stiffness"].get<double>(), 0.0);
  EXPECT_EQ(nrep["safety"]["clamped"].get<int>(), 0);
}

}  // namespace
}  // namespace naokick::test

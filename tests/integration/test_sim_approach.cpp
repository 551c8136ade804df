// The approach in the physics body, lockstep: a ball 0.46 m away, out of the kick's reach, with
// the target to its left. fakelola renders the body's bottom camera (--camera-image), and naokick
// --approach --images reads it: it walks to the stance in legs, the DMS placing the ball again
// before each leg once it is in view, then kicks. An image every 0.3 s (rendering is the test's
// cost), inside the 0.5 s the robot stands before each leg. The robot must not fall, must not touch
// the ball while walking, and the ball must roll toward the target.

#include <gtest/gtest.h>
#include <signal.h>

#include <cmath>
#include <numbers>

#include "loop_run.hpp"

namespace naokick::test {
namespace {

using namespace std::chrono_literals;

// Measured as this test was written: 4 walks (a turn, a walk, two corrections), the DMS placing
// the ball before the last three, the kick handed over 20.6 s after the first frame, the ball
// rolling 1.5° left of the target's direction.
TEST(SimApproach, AFarBallIsWalkedToAndKickedTowardTheTarget) {
  const fs::path dir = scratchDir("sim-approach");
  const fs::path sock = dir / "lola.sock";
  ChildProcess fake({NAOKICK_FAKELOLA,
                     "--sim",
                     "--lockstep",
                     "--socket",
                     sock.string(),
                     "--ball",
                     "0.45,-0.1",
                     "--target",
                     "2.5,0.3",
                     "--press-chest-at",
                     "50",
                     "--frames",
                     "4000",
                     "--exit-on-disconnect",
                     "--outcome",
                     (dir / "outcome.json").string(),
                     "--camera-image",
                     (dir / "bottom.png").string(),
                     "--camera-every",
                     "25",
                     "--config",
                     NAOKICK_CONFIG_DIR},
                    (dir / "fake.txt").string());
  ASSERT_TRUE(waitForSocket(sock, 10s)) << readText(dir / "fake.txt");
  ChildProcess nao(
      {NAOKICK_BINARY, "--lola", sock.string(), "--kick-ball", "0.45,-0.1", "--kick-target",
       "2.5,0.3", "--approach", "--images", (dir / "bottom.png").string(), "--once",
       "--no-realtime", "--report", (dir / "nao.json").string(), "--config", NAOKICK_CONFIG_DIR},
      (dir / "nao.txt").string());
  ASSERT_TRUE(fake.waitFor(150s).has_value()) << "fakelola did not finish";
  nao.signal(SIGTERM);
  ASSERT_TRUE(nao.waitFor(20s).has_value()) << readText(dir / "nao.txt");
  const nlohmann::json outcome = readJsonFile(dir / "outcome.json");
  const nlohmann::json report = readJsonFile(dir / "nao.json");
  std::cout << "approach: " << report["approach"]["walks"] << " walks, kick at "
            << report["approach"]["kick_handed_over_s"] << " s; ball " << outcome["ball"].dump()
            << "\n";
  EXPECT_FALSE(outcome["fell"].get<bool>());
  const auto& approach = report["approach"];
  EXPECT_GE(approach["walks"].get<int>(), 2) << "walked to the stance in legs";
  int measured = 0;
  for (const auto& a : approach["attempts"]) measured += a.value("ball_placed_by_dms", false);
  EXPECT_GE(measured, 1) << "the DMS placed the ball once it was in view";
  EXPECT_TRUE(approach["kicked"].get<bool>()) << readText(dir / "nao.txt");
  EXPECT_EQ(report["kicks_played"].get<int>(), approach["walks"].get<int>() + 1);
  const auto& ball = outcome["ball"];
  ASSERT_TRUE(ball["kicked"].get<bool>());
  // The outcome judges the ball from its first touch: a foot that bumped it while walking would
  // show as a roll of centimetres in some other direction.
  const double wanted = std::atan2(0.3 + 0.1, 2.5 - 0.45) * 180.0 / std::numbers::pi;
  EXPECT_NEAR(ball["direction_deg"].get<double>(), wanted, 6.0);
  EXPECT_GT(ball["distance_m"].get<double>(), 0.5);
  EXPECT_EQ(report["safety"]["clamped"].get<int>(), 0);
}

}  // namespace
}  // namespace naokick::test

// The ball must be clear of the standing feet: the paper's grid balls at x = 0.12 m are inside
// the right foot's front (its contour's tip is at x = 0.1015 m); Table II's is clear.

#include <gtest/gtest.h>

#include <filesystem>

#include "motion_fixture.hpp"
#include "naokick/kick/ball_clearance.hpp"

namespace naokick::kick {
namespace {

const KickConfig& kickConfig() {
  static const KickConfig c =
      loadKickConfig(std::filesystem::path(NAOKICK_CONFIG_DIR) / "kick.yaml");
  return c;
}
BallInFoot at(double x, double y) {
  return ballInStandingFeet(kickConfig(), test::realRobot().model, {x, y});
}

TEST(BallClearance, TheGridBallsAtTwelveCentimetresAreInsideTheRightFoot) {
  // The contour's tip 0.10147 m, the ball's back 0.12 − 0.0325: 14.0 mm, as the physics body
  // measures it (fakelola refuses the same ball with the same depth).
  EXPECT_NEAR(at(0.12, -0.05).depthM, 0.10147 - 0.0875, 2e-4);
  EXPECT_EQ(at(0.12, -0.05).foot, Side::Right);
  EXPECT_NEAR(at(0.12, -0.02).depthM, 0.0070, 5e-4);
  EXPECT_NEAR(at(0.12, -0.08).depthM, 0.0070, 5e-4);
}

TEST(BallClearance, TableTwosBallIsClearByItsGap) {
  // 0.15 − 0.0325 − 0.10147 = 16.0 mm in front of the tip: depth −16.0 mm.
  EXPECT_NEAR(at(0.15, -0.05).depthM, -(0.15 - 0.0325 - 0.10147), 2e-4);
  EXPECT_LT(at(1.0, 0.0).depthM, -0.8);
}

TEST(BallClearance, TheLeftFootIsTheMirrorAndABallOnAFootIsDeep) {
  const BallInFoot left = at(0.12, 0.05);
  EXPECT_EQ(left.foot, Side::Left);
  EXPECT_NEAR(left.depthM, at(0.12, -0.05).depthM, 1e-9);
  // Centred over the right sole: the whole radius and more.
  EXPECT_GT(at(0.03, -0.05).depthM, kickConfig().ballRadiusM);
  // Beside the outer edge (0.048 m out from the right sole's origin), just touching.
  EXPECT_NEAR(at(0.0, -0.05 - 0.048 - 0.0325).depthM, 0.0, 1e-9);
}

}  // namespace
}  // namespace naokick::kick

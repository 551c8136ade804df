// The simulated foot's front against the planner's contour (kick.yaml's (8)): wherever the ball
// touches it, MuJoCo's contact normal must be the contour's normal there. The kick aims the
// ball by that normal, so an error here is an error of every simulated kick's direction.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "naokick/model/foot_contour.hpp"
#include "naokick/physics/sim_body.hpp"
#include "naokick/physics/sim_scene.hpp"

namespace naokick::physics {
namespace {

using model::Side;

const SimScene& scene() {
  static const SimScene s = loadSimScene(NAOKICK_CONFIG_DIR);
  return s;
}

double headingDeg(const Eigen::Vector3d& v) {
  return std::atan2(v.y(), v.x()) * 180.0 / std::numbers::pi;
}

/// The largest |MuJoCo's normal − the contour's normal| (degrees, headings on the ground) over
/// balls touching `side`'s front every millimetre of the contour's range but its last 3 mm,
/// 0.2 mm deep. The robot stands (soles flat, so a sole-frame heading is a world heading up to
/// the sole's yaw, which is subtracted).
double largestNormalErrorDeg(Side side) {
  const SimScene& s = scene();
  SimBody body(s.mjcf, s.physics, s.limits, s.robot.motors);
  body.reset(s.stand, {1.0, 0.0});
  const Eigen::Isometry3d ankle = body.footInWorld(side == Side::Left);
  const double r = s.physics.ballRadiusM;
  const auto range = model::contourRange(s.robot.footFront.contour, side);
  double worst = 0.0;
  int touched = 0;
  for (double y = range.minM + 0.003; y <= range.maxM - 0.003; y += 0.001) {
    const model::ContourSample c = model::evaluateContour(s.robot.footFront.contour, side, y);
    const Eigen::Vector3d onContour{c.xSoleM, y, -s.robot.footHeightM};
    const Eigen::Vector3d centre = ankle * (onContour + (r - 0.0002) * c.normalInSole);
    try {
      body.reset(s.stand, centre.head<2>());
    } catch (const std::invalid_argument& e) {
      // Near the contour's ends the ball on the ground reaches under the front to the sole
      // box's edge, and inside the tip it reaches the other foot; in a kick the foot is lifted
      // and swung clear of both. Never this front itself: the ball is only 0.2 mm into it.
      const std::string front = side == Side::Left ? "LFront" : "RFront";
      EXPECT_EQ(std::string(e.what()).find(front), std::string::npos) << e.what();
      continue;
    }
    const auto normal = body.footBallNormal();
    EXPECT_TRUE(normal.has_value())
        << "the ball 0.2 mm into the front at y = " << y << " does not touch it";
    if (!normal) continue;
    ++touched;
    const double planned = headingDeg(ankle.linear() * c.normalInSole);
    const double error = std::remainder(headingDeg(*normal) - planned, 360.0);
    worst = std::max(worst, std::abs(error));
  }
  EXPECT_GT(touched, 40) << "the contour spans about 70 mm";
  return worst;
}

// The front is a convex hull of contour samples: a ball on one of its flat facets gets that
// facet's normal, not the curve's. At 24 facets (2.9 mm each) that was up to 1.5° off, the
// largest part of the Table II kick's error (docs/physics.md, item 12); 96 facets, 0.38°. At
// 240, 0.13°, most of it MuJoCo's MPR collision (a finer hull does not go below 0.1°).
TEST(PhysicsFootFront, TheContactNormalIsTheContoursWithinAFifthOfADegree) {
  EXPECT_LT(largestNormalErrorDeg(Side::Right), 0.2);
  EXPECT_LT(largestNormalErrorDeg(Side::Left), 0.2);
}

}  // namespace
}  // namespace naokick::physics

// sole_clearance: the gap between two sole outlines seen from above, and a sole's height.

#include <gtest/gtest.h>

#include <cmath>

#include "naokick/kick/sole_clearance.hpp"
#include "naokick/model/rotation.hpp"

namespace naokick::kick {
namespace {

namespace kin = model;
using Eigen::Isometry3d;
using Eigen::Vector3d;

SoleOutline sole() {
  SoleOutline s;  // a NAO-like outline (numbers of its own, not the config's)
  s.frontM = 0.110;
  s.backM = 0.050;
  s.innerM = 0.038;
  s.outerM = 0.048;
  return s;
}
Isometry3d at(double x, double y, double z = 0.0) {
  Isometry3d p = Isometry3d::Identity();
  p.translation() = Vector3d(x, y, z);
  return p;
}

TEST(SoleClearance, CornersFollowTheSide) {
  const auto left = soleCorners(sole(), Side::Left, at(0, 0));
  EXPECT_DOUBLE_EQ(left[0].y(), 0.048);   // outer edge +y for the left foot
  EXPECT_DOUBLE_EQ(left[1].y(), -0.038);  // inner edge toward the right foot
  const auto right = soleCorners(sole(), Side::Right, at(0, 0));
  EXPECT_DOUBLE_EQ(right[0].y(), -0.048);
  EXPECT_DOUBLE_EQ(right[1].y(), 0.038);
}

TEST(SoleClearance, GapOfTwoSideBySideSolesIsTheDistanceBetweenTheirInnerEdges) {
  // Origins 0.100 apart: inner edges at +0.062 and +0.038 → 24 mm.
  EXPECT_NEAR(soleGapM(sole(), Side::Left, at(0, 0.05), Side::Right, at(0, -0.05)), 0.024, 1e-12);
  // Order does not matter.
  EXPECT_NEAR(soleGapM(sole(), Side::Right, at(0, -0.05), Side::Left, at(0, 0.05)), 0.024, 1e-12);
  // One ahead of the other: the gap is corner to corner.
  const double dx = 0.160 + 0.03;  // right sole's back 30 mm ahead of the left's front
  EXPECT_NEAR(soleGapM(sole(), Side::Left, at(0, 0.05), Side::Right, at(dx, -0.05)),
              std::hypot(0.03, 0.024), 1e-12);
  // Height does not matter (seen from above).
  EXPECT_NEAR(soleGapM(sole(), Side::Left, at(0, 0.05), Side::Right, at(0, -0.05, 0.04)), 0.024,
              1e-12);
}

TEST(SoleClearance, TouchingOrOverlappingSolesHaveNoGap) {
  EXPECT_DOUBLE_EQ(soleGapM(sole(), Side::Left, at(0, 0.05), Side::Right, at(0, 0.03)), 0.0);
  EXPECT_DOUBLE_EQ(soleGapM(sole(), Side::Left, at(0, 0.0), Side::Right, at(0, 0.0)), 0.0);
  // Yawed across each other.
  Isometry3d yawed = at(0.03, -0.02);
  yawed.linear() = kin::rotZ(0.8);
  EXPECT_DOUBLE_EQ(soleGapM(sole(), Side::Left, at(0, 0.05), Side::Right, yawed), 0.0);
}

TEST(SoleClearance, HeightAboveTheGroundIsTheLowestCorner) {
  EXPECT_NEAR(soleHeightAboveGroundM(sole(), Side::Right, at(0.1, -0.05, 0.02)), 0.02, 1e-15);
  // Rolled by 0.1 rad about x: one long edge drops by its half-width · sin.
  Isometry3d rolled = at(0.0, 0.0, 0.02);
  rolled.linear() = kin::rotX(0.1);
  // For the right foot, +y is the inner edge (0.038): rotX(+0.1) lowers the −y (outer, 0.048).
  EXPECT_NEAR(soleHeightAboveGroundM(sole(), Side::Right, rolled), 0.02 - 0.048 * std::sin(0.1),
              1e-12);
  // Pitched toe down: the front edge drops by 0.110 · sin.
  Isometry3d pitched = at(0.0, 0.0, 0.02);
  pitched.linear() = kin::rotY(0.1);
  EXPECT_NEAR(soleHeightAboveGroundM(sole(), Side::Left, pitched), 0.02 - 0.110 * std::sin(0.1),
              1e-12);
  // Below the ground: negative.
  EXPECT_NEAR(soleHeightAboveGroundM(sole(), Side::Left, at(0, 0, -0.003)), -0.003, 1e-15);
}

}  // namespace
}  // namespace naokick::kick

// The shape search's answer moves with its request instead of jumping: a ball estimate a few
// tenths of a millimetre off (what the DMS gives for the Table II ball) gets nearly the same
// shape. With the hard smallest margin as its objective the search stopped anywhere on the
// plateau where that margin binds, and a 0.3 mm change rolled the swing sole by 2° more
// (docs/kick.md "Score").

#include <gtest/gtest.h>

#include <cmath>

#include "kick_fixture.hpp"
#include "motion_fixture.hpp"
#include "naokick/kick/whole_body_kick.hpp"

namespace naokick::kick {
namespace {

using Eigen::Vector3d;

KickBody body() { return test::realKickBody(); }
using test::kickConfig;
KickPlanResult planTableII(double dxM, double dyM) {
  const double r = kickConfig().ballRadiusM;
  return planKick(body(), kickConfig(),
                  {Vector3d(0.15 + dxM, -0.05 + dyM, r), Vector3d(2.0, 0.6, r)});
}

TEST(KickSearch, ABallEstimateASubMillimetreOffGetsNearlyTheSameShape) {
  const KickPlanResult nominal = planTableII(0.0, 0.0);
  ASSERT_TRUE(nominal.ok()) << nominal.message;
  const KickShape& a = nominal.kick.shape;
  // The DMS's error on the Table II ball is about (+0.2, +0.3) mm (docs/experiments.md).
  for (const auto& [dx, dy] : {std::pair{0.0002, 0.0003}, std::pair{0.0, -0.0003},
                               std::pair{0.0003, 0.0}, std::pair{-0.0003, 0.0003}}) {
    SCOPED_TRACE(::testing::Message() << "ball off by (" << dx * 1e3 << ", " << dy * 1e3 << ") mm");
    const KickPlanResult other = planTableII(dx, dy);
    ASSERT_TRUE(other.ok()) << other.message;
    const KickShape& b = other.kick.shape;
    // Angles within 0.6°, offsets within 2.5 mm: a few of the search's last steps.
    constexpr double kRad = 0.01;
    constexpr double kM = 0.0025;
    EXPECT_NEAR(a.torsoLeanRad, b.torsoLeanRad, kRad);
    EXPECT_NEAR(a.torsoPitchRad, b.torsoPitchRad, kRad);
    EXPECT_NEAR(a.swingRollRad, b.swingRollRad, kRad);
    EXPECT_NEAR(a.swingPitchRad, b.swingPitchRad, kRad);
    EXPECT_NEAR(a.comForwardM, b.comForwardM, kM);
    EXPECT_NEAR(a.comInwardM, b.comInwardM, kM);
    EXPECT_NEAR(a.hipDropM, b.hipDropM, kM);
    EXPECT_LE((a.startOffsetAlongKUpM - b.startOffsetAlongKUpM).norm(), kM);
    EXPECT_LE((a.endOffsetAlongKUpM - b.endOffsetAlongKUpM).norm(), kM);
  }
}

TEST(KickSearch, TheSearchScoreIsASoftMinimumJustBelowTheSmallestMargin) {
  const KickPlanResult r = planTableII(0.0, 0.0);
  ASSERT_TRUE(r.ok()) << r.message;
  const KickDiagnostics& d = r.kick.diagnostics;
  // −τ·log Σ exp(−mᵢ/τ) over seven margins, τ = 1 mm: between min − τ·log 7 and min.
  EXPECT_LE(d.searchScore, d.score);
  EXPECT_GE(d.searchScore, d.score - 0.001 * std::log(7.0) - 1e-12);
  // Not the smallest margin itself: the others pull on it.
  EXPECT_LT(d.searchScore, d.score - 1e-6);
}

}  // namespace
}  // namespace naokick::kick

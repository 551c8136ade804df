// Analytic leg IK: IK∘FK round trips on many random samples, the coupled two-leg solve, and
// unreachable / limit-violating / invalid targets.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>

#include "naokick/model/leg_ik.hpp"
#include "naokick/model/rotation.hpp"
#include "test_kinematics_common.hpp"

namespace naokick::model {
namespace {

using test::limits;
using test::model;

constexpr int kRoundTripSamples = 100000;  // per leg
/// Samples with the knee below this are skipped: at a straight knee the knee angle is an acos
/// near 1 (ill-conditioned) and hip pitch / ankle pitch trade off; negative knees are the second
/// (mirror) branch the IK never picks.
constexpr double kMinKneeRad = 0.05;

bool finite(const LegAngles& q) {
  return std::all_of(q.begin(), q.end(), [](double v) { return std::isfinite(v); });
}

bool insideLimits(const LegAngles& q, Side side) {
  for (std::size_t i = 0; i < kLegJointCount; ++i) {
    if (!limits()[lolaJoint(side, static_cast<LegJoint>(i))].contains(q[i])) return false;
  }
  return true;
}

TEST(LegIk, RoundTripOnRandomJointVectors) {
  std::mt19937_64 rng(42);
  for (const Side side : {Side::Left, Side::Right}) {
    double worstPositionM = 0.0;
    double worstRotationRad = 0.0;
    double worstJointRad = 0.0;
    int used = 0;
    int skipped = 0;
    int notReachable = 0;
    while (used < kRoundTripSamples) {
      const LegAngles q = test::randomLeg(rng, side);
      if (q[index(LegJoint::KneePitch)] < kMinKneeRad) {
        ++skipped;
        continue;
      }
      ++used;
      const Eigen::Isometry3d target = soleInTorso(model(), side, q);
      const LegIkResult r = solveLegIk(model(), limits(), side, target);
      if (!r.reachable()) {
        ++notReachable;
        continue;
      }
      const Eigen::Isometry3d reached = soleInTorso(model(), side, r.anglesRad);
      worstPositionM =
          std::max(worstPositionM, (reached.translation() - target.translation()).norm());
      worstRotationRad =
          std::max(worstRotationRad, rotationAngleBetweenRad(reached.linear(), target.linear()));
      for (std::size_t i = 0; i < kLegJointCount; ++i)
        worstJointRad = std::max(worstJointRad, std::abs(r.anglesRad[i] - q[i]));
    }
    const std::string leg = side == Side::Left ? "left" : "right";
    std::cout << "[ IK∘FK " << leg << " ] " << used << " samples (knee >= " << kMinKneeRad
              << " rad; " << skipped << " skipped), worst position error " << worstPositionM
              << " m, worst rotation error " << worstRotationRad << " rad, worst joint difference "
              << worstJointRad << " rad\n";
    RecordProperty(leg + "_samples", used);
    RecordProperty(leg + "_worst_position_error_m", std::to_string(worstPositionM));
    RecordProperty(leg + "_worst_rotation_error_rad", std::to_string(worstRotationRad));
    RecordProperty(leg + "_worst_joint_difference_rad", std::to_string(worstJointRad));
    EXPECT_EQ(notReachable, 0);
    EXPECT_LT(worstPositionM, 1e-9);
    EXPECT_LT(worstRotationRad, 1e-9);
    EXPECT_LT(worstJointRad, 1e-9);  // unique solution: the same joints come back
  }
}

TEST(LegIk, CoupledLegsMeetTheSupportFootExactly) {
  std::mt19937_64 rng(11);
  double worstSupportM = 0.0;
  double worstSupportRad = 0.0;
  double worstOtherM = 0.0;
  double worstYawRad = 0.0;
  for (int i = 0; i < 20000; ++i) {
    const Side support = i % 2 == 0 ? Side::Left : Side::Right;
    const Side other = otherSide(support);
    const LegAngles qs = test::randomLeg(rng, support);
    LegAngles qo = test::randomLeg(rng, other);
    if (qs[index(LegJoint::KneePitch)] < kMinKneeRad ||
        qo[index(LegJoint::KneePitch)] < kMinKneeRad)
      continue;
    qo[index(LegJoint::HipYawPitch)] = qs[index(LegJoint::HipYawPitch)];  // one motor
    const Eigen::Isometry3d supportSole = soleInTorso(model(), support, qs);
    const Eigen::Isometry3d otherSole = soleInTorso(model(), other, qo);
    // Ask the other foot for an extra yaw about its own sole normal: the one thing it cannot do.
    const double extraYaw = std::uniform_real_distribution<double>(-0.3, 0.3)(rng);
    Eigen::Isometry3d otherTarget = otherSole;
    otherTarget.linear() = otherSole.linear() * rotZ(extraYaw);
    const Eigen::Isometry3d& left = support == Side::Left ? supportSole : otherTarget;
    const Eigen::Isometry3d& right = support == Side::Left ? otherTarget : supportSole;
    const LegsIkResult r = solveLegsIk(model(), limits(), left, right, support);
    ASSERT_TRUE(r.reachable()) << describe(r.supportLeg, support) << " / "
                               << describe(r.otherLeg, other);
    const Eigen::Isometry3d s = soleInTorso(model(), support, r.supportLeg.anglesRad);
    worstSupportM = std::max(worstSupportM, (s.translation() - supportSole.translation()).norm());
    worstSupportRad =
        std::max(worstSupportRad, rotationAngleBetweenRad(s.linear(), supportSole.linear()));
    EXPECT_EQ(r.otherLeg.anglesRad[0], r.supportLeg.anglesRad[0]);
    const Eigen::Isometry3d o = soleInTorso(model(), other, r.otherLeg.anglesRad);
    worstOtherM = std::max(worstOtherM, (o.translation() - otherTarget.translation()).norm());
    worstYawRad = std::max(worstYawRad, std::abs(r.otherLeg.soleYawErrorRad - extraYaw));
    // The reached sole times the reported yaw error is the requested sole.
    EXPECT_LT(rotationAngleBetweenRad(o.linear() * rotZ(r.otherLeg.soleYawErrorRad),
                                      otherTarget.linear()),
              1e-9);
    JointAngles all{};
    r.writeTo(all);
    EXPECT_EQ(all[lola::Joint::LHipYawPitch], r.supportLeg.anglesRad[0]);
  }
  std::cout << "[ coupled ] support foot worst " << worstSupportM << " m, " << worstSupportRad
            << " rad; other sole position worst " << worstOtherM
            << " m; yaw error reported to within " << worstYawRad << " rad\n";
  RecordProperty("coupled_support_worst_position_error_m", std::to_string(worstSupportM));
  RecordProperty("coupled_other_yaw_report_error_rad", std::to_string(worstYawRad));
  EXPECT_LT(worstSupportM, 1e-9);
  EXPECT_LT(worstSupportRad, 1e-9);
  EXPECT_LT(worstOtherM, 1e-9);
  EXPECT_LT(worstYawRad, 1e-9);
}

TEST(LegIk, SameFootTargetsGiveAMatchingOtherLegWithoutYawError) {
  // The stand-like case: both soles flat, yaw 0 → HipYawPitch 0 and no yaw error.
  const Eigen::Isometry3d left = poseFromXyzRpy({0.01, 0.05, -0.30}, {0, 0, 0});
  const Eigen::Isometry3d right = poseFromXyzRpy({0.01, -0.05, -0.30}, {0, 0, 0});
  const LegsIkResult r = solveLegsIk(model(), limits(), left, right, Side::Right);
  ASSERT_TRUE(r.reachable());
  EXPECT_NEAR(r.supportLeg.anglesRad[0], 0.0, 1e-12);
  EXPECT_NEAR(r.otherLeg.soleYawErrorRad, 0.0, 1e-12);
  EXPECT_NEAR(r.leg(Side::Left).anglesRad[index(LegJoint::HipRoll)],
              -r.leg(Side::Right).anglesRad[index(LegJoint::HipRoll)], 1e-12);
}

TEST(LegIk, TooFarStretchesTheLegTowardTheTarget) {
  const Eigen::Isometry3d target = poseFromXyzRpy({0.05, 0.08, -0.40}, {0, 0, 0});
  const LegIkResult r = solveLegIk(model(), limits(), Side::Left, target);
  EXPECT_FALSE(r.reachable());
  EXPECT_EQ(r.reason, IkReason::TooFar);
  EXPECT_TRUE(finite(r.anglesRad));
  EXPECT_TRUE(insideLimits(r.anglesRad, Side::Left));
  EXPECT_NEAR(r.anglesRad[index(LegJoint::KneePitch)], 0.0, 1e-12);  // stretched
  EXPECT_NEAR(r.maxHipToAnkleM, 0.2029, 1e-12);
  // The ankle ends up on the line from the hip toward the requested ankle.
  const Eigen::Vector3d hip = model().hipInTorsoM(Side::Left);
  const Eigen::Vector3d wanted =
      target.translation() + target.linear().col(2) * model().footHeightM - hip;
  const Eigen::Isometry3d reached = soleInTorso(model(), Side::Left, r.anglesRad);
  const Eigen::Vector3d got =
      reached.translation() + reached.linear().col(2) * model().footHeightM - hip;
  EXPECT_LT((got.normalized() - wanted.normalized()).norm(), 1e-9);
  EXPECT_NEAR(got.norm(), 0.2029, 1e-9);
  EXPECT_GT(r.positionErrorM, 0.05);
  EXPECT_NE(describe(r, Side::Left).find("too far"), std::string::npos) << describe(r, Side::Left);
}

TEST(LegIk, ALimitViolationNamesTheJoint) {
  // The ankle straight below the hip, the sole rolled −0.6 rad: with the hip above the ankle the
  // ankle roll is fixed by geometry, and LAnkleRoll would have to go to −0.6 (limit −0.3978).
  Eigen::Isometry3d target = poseFromXyzRpy({0.0, 0.05, 0.0}, {-0.6, 0, 0});
  target.translation() =
      Eigen::Vector3d(0.0, 0.05, -0.27) - target.linear().col(2) * model().footHeightM;
  const LegIkResult r = solveLegIk(model(), limits(), Side::Left, target);
  EXPECT_FALSE(r.reachable());
  EXPECT_EQ(r.reason, IkReason::JointLimit);
  ASSERT_TRUE(r.limitedJoint.has_value());
  EXPECT_EQ(*r.limitedJoint, LegJoint::AnkleRoll);
  EXPECT_NEAR(r.limitExcessRad, 0.6 - 0.3978, 1e-9);
  EXPECT_TRUE(insideLimits(r.anglesRad, Side::Left));
  EXPECT_NEAR(r.anglesRad[index(LegJoint::AnkleRoll)], -0.3978, 1e-12);
  EXPECT_NE(describe(r, Side::Left).find("LAnkleRoll"), std::string::npos)
      << describe(r, Side::Left);

  // Too close: the knee cannot fold far enough.
  const LegIkResult close =
      solveLegIk(model(), limits(), Side::Right, poseFromXyzRpy({0, -0.05, -0.16}, {0, 0, 0}));
  EXPECT_EQ(close.reason, IkReason::JointLimit);
  ASSERT_TRUE(close.limitedJoint.has_value());
  EXPECT_EQ(*close.limitedJoint, LegJoint::KneePitch);
  EXPECT_TRUE(insideLimits(close.anglesRad, Side::Right));
}

TEST(LegIk, InvalidTargetsAreRefusedWithoutNaN) {
  Eigen::Isometry3d nan = Eigen::Isometry3d::Identity();
  nan.translation().x() = std::numeric_limits<double>::quiet_NaN();
  Eigen::Isometry3d scaled = Eigen::Isometry3d::Identity();
  scaled.linear() *= 2.0;
  for (const Eigen::Isometry3d& t : {nan, scaled}) {
    const LegIkResult r = solveLegIk(model(), limits(), Side::Left, t);
    EXPECT_EQ(r.reason, IkReason::InvalidTarget);
    EXPECT_FALSE(r.reachable());
    EXPECT_TRUE(finite(r.anglesRad));
  }
  const LegIkResult r =
      solveLegIkWithHipYawPitch(model(), limits(), Side::Right, Eigen::Isometry3d::Identity(),
                                std::numeric_limits<double>::infinity());
  EXPECT_EQ(r.reason, IkReason::InvalidTarget);
}

TEST(LegIk, RandomTargetsNeverGiveNaNOrBrokenLimitsAndReachableMeansMet) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> pos(-0.35, 0.35);
  std::uniform_real_distribution<double> ang(-std::numbers::pi, std::numbers::pi);
  int reachable = 0;
  for (int i = 0; i < 100000; ++i) {
    const Side side = i % 2 == 0 ? Side::Left : Side::Right;
    const Eigen::Isometry3d t = poseFromXyzRpy({pos(rng), pos(rng), pos(rng) - 0.2},
                                               {ang(rng) / 3, ang(rng) / 3, ang(rng) / 3});
    const LegIkResult r = solveLegIk(model(), limits(), side, t);
    ASSERT_TRUE(finite(r.anglesRad));
    ASSERT_TRUE(insideLimits(r.anglesRad, side));
    ASSERT_TRUE(std::isfinite(r.positionErrorM) && std::isfinite(r.rotationErrorRad));
    const Eigen::Isometry3d reached = soleInTorso(model(), side, r.anglesRad);
    const double err = (reached.translation() - t.translation()).norm();
    if (r.reachable()) {
      ++reachable;
      ASSERT_LT(err, 1e-9);
      ASSERT_LT(rotationAngleBetweenRad(reached.linear(), t.linear()), 1e-9);
    } else {
      ASSERT_NE(r.reason, IkReason::Reachable);
      ASSERT_NEAR(r.positionErrorM, err, 1e-12);
    }
    const LegIkResult c = solveLegIkWithHipYawPitch(model(), limits(), side, t, ang(rng) / 3);
    ASSERT_TRUE(finite(c.anglesRad));
    ASSERT_TRUE(insideLimits(c.anglesRad, side));
  }
  std::cout << "[ random targets ] " << reachable << " of 100000 reachable\n";
  EXPECT_GT(reachable, 100);
}

}  // namespace
}  // namespace naokick::model

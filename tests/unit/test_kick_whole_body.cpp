// The whole-body kick of Table II, checked from its joint trajectory alone (FK of the commanded
// joints, not the planner's own figures), and the refusals.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "kick_fixture.hpp"
#include "motion_fixture.hpp"
#include "naokick/kick/kick_search.hpp"
#include "naokick/kick/sole_clearance.hpp"
#include "naokick/kick/whole_body_kick.hpp"
#include "naokick/model/center_of_mass.hpp"
#include "naokick/model/forward_kinematics.hpp"
#include "naokick/model/rotation.hpp"
#include "naokick/model/support_polygon.hpp"

namespace naokick::kick {
namespace {

namespace kin = model;
using Eigen::Isometry3d;
using Eigen::Vector3d;

const motion::MotionConfig& motionConfig() { return test::realConfig(); }
KickBody body() { return test::realKickBody(); }
using test::kickConfig;
KickRequest request(double bx, double by, double tx, double ty) {
  const double r = kickConfig().ballRadiusM;
  return {Vector3d(bx, by, r), Vector3d(tx, ty, r)};
}
const KickPlanResult& tableII() {
  static const KickPlanResult r = planKick(body(), kickConfig(), request(0.15, -0.05, 2.0, 0.6));
  return r;
}

TEST(WholeBodyKick, TableIIIsExecutedWithItsRequirementsMet) {
  const KickPlanResult& r = tableII();
  ASSERT_TRUE(r.ok()) << refusalName(r.reason) << ": " << r.message;
  const KickDiagnostics& d = r.kick.diagnostics;
  EXPECT_EQ(r.kick.supportLeg, Side::Left);
  EXPECT_GE(d.minComMarginM, kickConfig().comMarginM);
  EXPECT_GE(d.minSoleGapM, kickConfig().footClearanceM);
  EXPECT_LE(d.contactErrorM, 0.002);
  EXPECT_LE(d.contactNormalErrorRad, 0.5 * std::numbers::pi / 180.0);
  EXPECT_LE(d.maxSpeedRatio, 1.0);
  EXPECT_GE(d.score, 0.0);
  // The search keeps the kick as strong as the config's via points make it.
  KickShape nominal = defaultShape(kickConfig());
  const KickPlanResult flat =
      evaluateKick(body(), kickConfig(), request(0.15, -0.05, 2.0, 0.6), nominal, 3);
  EXPECT_GE(r.kick.geometry.contactSpeedMps, flat.kick.geometry.contactSpeedMps - 0.0051);
}

TEST(WholeBodyKick, TableIITrajectoryCarriesItsZmpInTheSupportSoleWhereTheBodyStandsOnOneFoot) {
  // The balance compares the support foot's measured CoP with it (StanceBalance).
  const KickPlanResult& r = tableII();
  ASSERT_TRUE(r.ok()) << r.message;
  const model::JointTrajectory& t = *r.kick.trajectory;
  std::size_t single = 0, withZmp = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const std::optional<Eigen::Vector2d> zmp = t.zmpInSupportSole(i);
    if (t.support(i) == model::Support::Both) {
      EXPECT_FALSE(zmp) << "tick " << i << " stands on both feet";
      continue;
    }
    ++single;
    if (!zmp) continue;
    ++withZmp;
    // Inside the support sole by the plan's ZMP margin (less a rounding to float).
    EXPECT_GE(model::soleEdgeMarginM(body().robot.model.sole, Side::Left, *zmp),
              kickConfig().zmpMarginM - 1e-6)
        << "tick " << i;
  }
  EXPECT_GT(single, 50U);
  // Every single-support tick but the last (its ZMP needs the tick after it).
  EXPECT_GE(withZmp + 1, single);
  EXPECT_FALSE(t.zmpInSupportSole(t.size()));
}

TEST(WholeBodyKick, TableIITrajectoryStartsAndEndsOnTheStandAndStaysInsideLimitsAndSpeeds) {
  const KickPlanResult& r = tableII();
  ASSERT_TRUE(r.ok()) << r.message;
  ASSERT_NE(r.kick.trajectory, nullptr);
  const model::JointTrajectory& t = *r.kick.trajectory;
  const motion::MotionConfig& mc = motionConfig();
  ASSERT_EQ(t.size(), r.kick.diagnostics.ticks);
  ASSERT_GT(t.size(), 100U);
  for (std::size_t j = 0; j < lola::kJointCount; ++j) {
    EXPECT_NEAR(t.front()[j], mc.stand.postureRad[j], 1e-9)
        << lola::name(static_cast<lola::Joint>(j));
    EXPECT_NEAR(t.back()[j], mc.stand.postureRad[j], 1e-9)
        << lola::name(static_cast<lola::Joint>(j));
  }
  for (std::size_t i = 0; i < t.size(); ++i) {
    for (std::size_t j = 0; j < lola::kJointCount; ++j) {
      const auto& l = test::realRobot().limits[j];
      ASSERT_GE(t[i][j], l.minRad)
          << "tick " << i << " " << lola::name(static_cast<lola::Joint>(j));
      ASSERT_LE(t[i][j], l.maxRad)
          << "tick " << i << " " << lola::name(static_cast<lola::Joint>(j));
      if (i > 0) {
        const double allowed = l.maxStepRad(mc.safety.speedFraction);
        ASSERT_LE(std::abs(t[i][j] - t[i - 1][j]), allowed * (1.0 + 1e-12))
            << "tick " << i << " " << lola::name(static_cast<lola::Joint>(j));
      }
    }
  }
}

/// The balance, clearance and contact requirements again, but from the joints alone: the
/// support sole is on the ground, so everything is measured in its frame.
TEST(WholeBodyKick, TableIIMeetsItsRequirementsByForwardKinematicsOfTheJoints) {
  const KickPlanResult& r = tableII();
  ASSERT_TRUE(r.ok()) << r.message;
  const std::vector<model::JointAngles>& t = r.kick.plannedPoses;  // the plan, not its commands
  ASSERT_EQ(t.size(), r.kick.trajectory->size());
  const kin::RobotModel& m = test::realRobot().model;
  const Side support = r.kick.supportLeg;
  const Side swing = kin::otherSide(support);
  const KickDiagnostics& d = r.kick.diagnostics;
  const auto traction = d.phaseStart[static_cast<std::size_t>(Phase::Traction)];
  const auto ret = d.phaseStart[static_cast<std::size_t>(Phase::Return)];
  ASSERT_LT(traction, d.contactTick);
  ASSERT_LT(d.contactTick, ret);
  const model::JointAngles& stand = motionConfig().stand.postureRad;
  const Isometry3d supportInRobot = kin::robotFrameInTorso(m, stand).inverse(Eigen::Isometry) *
                                    kin::soleInTorso(m, support, kin::legAngles(stand, support));
  double minCom = 1.0, minGap = 1.0, minGround = 1.0;
  for (std::size_t i = traction - 1; i < ret; ++i) {  // the last incline tick is single support
    const Isometry3d torsoInSupport =
        kin::soleInTorso(m, support, kin::legAngles(t[i], support)).inverse(Eigen::Isometry);
    const Vector3d com = torsoInSupport * kin::comInTorso(m, t[i]);
    minCom = std::min(minCom, kin::soleEdgeMarginM(m.sole, support, com.head<2>()));
    const Isometry3d swingInSupport =
        torsoInSupport * kin::soleInTorso(m, swing, kin::legAngles(t[i], swing));
    minGap =
        std::min(minGap, soleGapM(m.sole, support, Isometry3d::Identity(), swing, swingInSupport));
    if (i >= traction && i + 1 < ret) {
      minGround = std::min(minGround, soleHeightAboveGroundM(m.sole, swing, swingInSupport));
    }
  }
  EXPECT_GE(minCom, kickConfig().comMarginM);
  EXPECT_NEAR(minCom, d.minComMarginM, 1e-6);
  EXPECT_GE(minGap, kickConfig().footClearanceM);
  EXPECT_GE(minGround, 0.0);
  // At t_k the contour's contact point meets p_Bc.
  const std::size_t k = d.contactTick;
  const Isometry3d swingInRobot =
      supportInRobot *
      kin::soleInTorso(m, support, kin::legAngles(t[k], support)).inverse(Eigen::Isometry) *
      kin::soleInTorso(m, swing, kin::legAngles(t[k], swing));
  const Vector3d contact = swingInRobot * r.kick.geometry.footContact.contactInSoleM;
  EXPECT_LE((contact - r.kick.geometry.ballContactInRobotM).norm(), 0.002);
  EXPECT_LE((r.kick.contactPointPathInRobot.at(k) - contact).norm(), 1e-9);
}

/// The kicking sole's yaw against the support sole's, by FK of the planned joints.
double swingYawInSupport(const WholeBodyKick& kick, std::size_t tick) {
  const model::JointAngles& q = kick.plannedPoses.at(tick);
  const kin::RobotModel& m = test::realRobot().model;
  const Side swing = kin::otherSide(kick.supportLeg);
  const Isometry3d support =
      kin::soleInTorso(m, kick.supportLeg, kin::legAngles(q, kick.supportLeg));
  const Eigen::Matrix3d r =
      support.linear().transpose() * kin::soleInTorso(m, swing, kin::legAngles(q, swing)).linear();
  return kin::rpyFromRotation(r).z();
}

// The shared HipYawPitch turns the kicking sole as the hip pitches; in the physics body the
// sole lagged a drift of 2–3° and the ball rolled 2–3.5° off θ. The search scores the drift
// up to contact, and the diagnostics report it as the joints give it.
TEST(WholeBodyKick, TheKickingSolesYawDriftToContactIsReportedAndKeptSmall) {
  for (const auto& [tx, ty] : {std::pair{2.0, 0.6}, std::pair{1.7, 0.45}}) {
    const KickPlanResult r = planKick(body(), kickConfig(), request(0.15, -0.05, tx, ty));
    ASSERT_TRUE(r.ok()) << refusalName(r.reason) << ": " << r.message;
    const KickDiagnostics& d = r.kick.diagnostics;
    double low = 1e9, high = -1e9;
    for (std::size_t i = d.phaseStart[static_cast<std::size_t>(Phase::Kick)] + 1;
         i <= d.contactTick; ++i) {
      const double yaw = swingYawInSupport(r.kick, i);
      low = std::min(low, yaw);
      high = std::max(high, yaw);
    }
    std::printf("target (%.2f, %.2f): yaw drift %.3f deg (diagnostics %.3f deg)\n", tx, ty,
                (high - low) * 180.0 / std::numbers::pi,
                d.swingYawDriftRad * 180.0 / std::numbers::pi);
    // 0.2°: the sole pitches along the kick path (KickShape::kickPitchRadPerM) and rolls, and
    // the yaw of its roll-pitch-yaw angles is not quite the IK's yaw about the vertical.
    EXPECT_NEAR(high - low, d.swingYawDriftRad, 0.2 * std::numbers::pi / 180.0);
    EXPECT_LT(d.swingYawDriftRad, 4.0 * std::numbers::pi / 180.0);
  }
}

// The shape the search chose for p_Ty +0.45 before it scored the drift (session 7): its
// torso pitched 0.18 rad forward and the sole's yaw drifted 1.9° to contact. The search now
// finds a shape with less.
TEST(WholeBodyKick, TheSearchPrefersLessYawDriftThanTheShapeItChoseWithout) {
  KickShape before = defaultShape(kickConfig());
  before.comForwardM = 0.0;
  before.comInwardM = 0.01925;
  before.torsoLeanRad = 0.16;
  before.torsoPitchRad = 0.18;
  before.hipDropM = 0.01;
  before.swingRollRad = 0.15;
  before.swingPitchRad = -0.04;
  // Under today's requirements (the ZMP, the faster swing) that shape is refused; its drift is
  // computed all the same.
  const KickPlanResult old =
      evaluateKick(body(), kickConfig(), request(0.15, -0.05, 1.7, 0.45), before, 1);
  ASSERT_GT(old.kick.diagnostics.contactTick, 0U) << refusalName(old.reason) << ": " << old.message;
  const KickPlanResult now = planKick(body(), kickConfig(), request(0.15, -0.05, 1.7, 0.45));
  ASSERT_TRUE(now.ok());
  std::printf("drift before %.3f deg, now %.3f deg\n",
              old.kick.diagnostics.swingYawDriftRad * 180.0 / std::numbers::pi,
              now.kick.diagnostics.swingYawDriftRad * 180.0 / std::numbers::pi);
  EXPECT_LT(now.kick.diagnostics.swingYawDriftRad, 0.75 * old.kick.diagnostics.swingYawDriftRad);
}

TEST(WholeBodyKick, ABallFarAwayIsRefusedAsUnreachableWithAStepSuggested) {
  // Table II moved 0.4 m forward: the ball out of reach, θ the same (19.4°).
  const KickRequest far = request(0.55, -0.05, 2.4, 0.6);
  const KickPlanResult r = planKick(body(), kickConfig(), far);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.reason, KickRefusal::Unreachable) << r.message;
  EXPECT_FALSE(r.message.empty());
  EXPECT_EQ(r.kick.trajectory, nullptr);
  ASSERT_TRUE(r.offsetFound) << r.message;
  EXPECT_GT(r.suggestedOffsetM.x(), 0.3);  // forward, most of the way to the ball
  // The suggestion does fit.
  KickRequest there = far;
  there.ballInRobotM.head<2>() -= r.suggestedOffsetM;
  there.targetInRobotM.head<2>() -= r.suggestedOffsetM;
  EXPECT_TRUE(planKick(body(), kickConfig(), there).ok());
}

// A ball a metre away (the walk's approach asks often): refused at once, without a shape
// search, with a step near the one that puts it on the Table II spot, and that step does fit.
TEST(WholeBodyKick, ABallBeyondEveryKicksReachIsRefusedWithoutASearch) {
  const KickRequest far = request(1.0, 0.35, 3.0, 0.8);
  KickSearchStats stats;
  const KickPlanResult r = planKick(body(), kickConfig(), far, stats);
  EXPECT_EQ(r.reason, KickRefusal::Unreachable) << r.message;
  EXPECT_FALSE(stats.searchedCold);
  EXPECT_NE(r.message.find("beyond every kick's reach"), std::string::npos) << r.message;
  EXPECT_EQ(r.kick.trajectory, nullptr);
  ASSERT_TRUE(r.offsetFound);
  // Within the step grid (±6 cm) of the step that puts the ball on the Table II spot.
  EXPECT_LE(std::abs(r.suggestedOffsetM.x() - (1.0 - 0.15)), 0.06 + 1e-9);
  EXPECT_LE(std::abs(r.suggestedOffsetM.y() - (0.35 - 0.05)), 0.06 + 1e-9);
  KickRequest there = far;
  there.ballInRobotM.head<2>() -= r.suggestedOffsetM;
  there.targetInRobotM.head<2>() -= r.suggestedOffsetM;
  EXPECT_TRUE(planKick(body(), kickConfig(), there).ok());
}

// The paper's grid ball (0.12, −0.05) lies 14 mm inside the standing right foot's front.
TEST(WholeBodyKick, ABallInsideAStandingFootIsRefusedByName) {
  const KickPlanResult r = planKick(body(), kickConfig(), request(0.12, -0.05, 1.7, 0.55));
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.reason, KickRefusal::BallInFoot);
  EXPECT_EQ(refusalName(r.reason), "ball-in-foot");
  EXPECT_NE(r.message.find("the ball at (0.120, -0.050) is 14.0 mm inside the standing right foot"),
            std::string::npos)
      << r.message;
  EXPECT_EQ(r.kick.trajectory, nullptr);
}

TEST(WholeBodyKick, ATargetAtTheBallIsRefusedAsGeometry) {
  const KickPlanResult r = planKick(body(), kickConfig(), request(0.15, -0.05, 0.15, -0.05));
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.reason, KickRefusal::Geometry);
  EXPECT_FALSE(r.message.empty());
  EXPECT_FALSE(r.offsetFound);
  EXPECT_EQ(r.kick.trajectory, nullptr);
}

TEST(WholeBodyKick, AnUnreachableShapeScoresByHowFarItMisses) {
  // Hips raised far past the stretched legs: every single-support pose misses, and more so the
  // higher they are; the score says so (a graded score lets the search climb out).
  KickShape a = defaultShape(kickConfig());
  a.hipDropM = -0.03;
  KickShape b = a;
  b.hipDropM = -0.05;
  const KickRequest q = request(0.15, -0.05, 2.0, 0.6);
  const KickPlanResult ra = evaluateKick(body(), kickConfig(), q, a, 3);
  const KickPlanResult rb = evaluateKick(body(), kickConfig(), q, b, 3);
  ASSERT_EQ(ra.reason, KickRefusal::Unreachable) << ra.message;
  ASSERT_EQ(rb.reason, KickRefusal::Unreachable) << rb.message;
  EXPECT_GT(ra.kick.diagnostics.worstMissM, 0.0);
  EXPECT_GT(rb.kick.diagnostics.worstMissM, ra.kick.diagnostics.worstMissM);
  EXPECT_LT(rb.kick.diagnostics.score, ra.kick.diagnostics.score);
  EXPECT_LE(ra.kick.diagnostics.score, -ra.kick.diagnostics.worstMissM);
}

}  // namespace
}  // namespace naokick::kick

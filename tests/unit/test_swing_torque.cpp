// The swing leg's motors against the plan (swing_torque.hpp): the torque–speed line, a leg held
// still carrying its own weight, an accelerated leg its inertia, and the kick judged by them.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "kick_fixture.hpp"
#include "naokick/kick/kick_search.hpp"
#include "naokick/kick/plan_summary.hpp"
#include "naokick/kick/swing_torque.hpp"
#include "naokick/kick/whole_body_kick.hpp"

namespace naokick::kick {
namespace {

using model::LegJoint;
using model::Side;

const model::RobotModel& robotModel() { return test::realRobot().model; }

/// The right leg at `q` under a torso standing still at the origin.
LegState rightLeg(const model::JointAngles& q) {
  return legStateOf(robotModel(), Side::Right, Eigen::Isometry3d::Identity(), q);
}

model::JointAngles legForward(double hipPitchRad) {
  model::JointAngles q = test::realConfig().stand.postureRad;
  q[lola::Joint::RHipPitch] = hipPitchRad;
  return q;
}

constexpr double kTick = 0.012;

TEST(SwingTorque, TheMotorGivesItsStallTorqueAtRestAndNothingAtItsNoLoadSpeed) {
  EXPECT_DOUBLE_EQ(motorLoad(1.0, 0.0, 2.0, 6.4), 0.5);
  EXPECT_DOUBLE_EQ(motorLoad(1.0, 3.2, 2.0, 6.4), 1.0);    // half the speed: half the torque
  EXPECT_DOUBLE_EQ(motorLoad(-1.0, -3.2, 2.0, 6.4), 1.0);  // the same turning the other way
  EXPECT_DOUBLE_EQ(motorLoad(-1.0, 3.2, 2.0, 6.4), 0.5);   // braking: the whole stall torque
  EXPECT_EQ(motorLoad(0.1, 6.4, 2.0, 6.4), std::numeric_limits<double>::infinity());
}

TEST(SwingTorque, ALegHeldForwardCarriesTheMomentOfItsLinksWeightAboutTheHip) {
  const model::JointAngles q = legForward(-0.6);
  const LegState s = rightLeg(q);
  const LegTorques t = legTorquesAt(robotModel(), test::realRobot().limits, Side::Right, s, 0.0, s,
                                    kTick, s, 2.0 * kTick);
  // The weight's moment about the hip-pitch axis (y of its frame): each link below the hip at its
  // CoM, lever = horizontal distance along x of {R} (the hip axis stays along y here).
  const std::size_t hip = model::index(LegJoint::HipPitch);
  const Eigen::Vector3d pivot = s.linkInRobot[hip].translation();
  double expected = 0.0;
  for (std::size_t i = hip; i < model::kLegJointCount; ++i) {
    const model::LinkMass& link = robotModel().leg[1][i];
    const double leverM = (s.linkInRobot[i] * link.comM - pivot).x();
    expected += -link.massKg * 9.81 * leverM;  // holding a leg ahead: a torque lifting it, −y
  }
  EXPECT_LT(t.torqueNm[hip], -0.3);
  EXPECT_NEAR(t.torqueNm[hip], expected, 0.02 * std::abs(expected));
  EXPECT_DOUBLE_EQ(t.speedRadPerS[hip], 0.0);
  EXPECT_NEAR(
      t.load[hip],
      std::abs(t.torqueNm[hip]) / robotModel().motors.of(lola::Joint::RHipPitch).stallTorqueNm,
      1e-12);
}

TEST(SwingTorque, AnAcceleratedHipCarriesTheLegsInertiaAndItsRotor) {
  const double accel = 100.0;  // rad/s²: from rest, 7.2 mrad in the first 12 ms
  const LegState s0 = rightLeg(legForward(-0.3));
  const LegState s1 = rightLeg(legForward(-0.3));
  const LegState s2 = rightLeg(legForward(-0.3 - accel * kTick * kTick));
  const auto& limits = test::realRobot().limits;
  const LegTorques still =
      legTorquesAt(robotModel(), limits, Side::Right, s0, 0.0, s1, kTick, s1, 2.0 * kTick);
  const LegTorques moving =
      legTorquesAt(robotModel(), limits, Side::Right, s0, 0.0, s1, kTick, s2, 2.0 * kTick);
  const std::size_t hip = model::index(LegJoint::HipPitch);
  // The leg's inertia about the hip: between its links' point masses alone (a lower bound) and
  // that plus each link's largest own moment; the rotor on top. Turning forward is about −y.
  const Eigen::Vector3d pivot = s1.linkInRobot[hip].translation();
  double pointMasses = 0.0;
  double ownMax = 0.0;
  for (std::size_t i = hip; i < model::kLegJointCount; ++i) {
    const model::LinkMass& link = robotModel().leg[1][i];
    const Eigen::Vector3d r = s1.linkInRobot[i] * link.comM - pivot;
    pointMasses += link.massKg * (r.x() * r.x() + r.z() * r.z());
    ownMax += link.inertiaKgM2 ? link.inertiaKgM2->diagonal().maxCoeff() : 0.0;
  }
  const double rotor = robotModel().motors.of(lola::Joint::RHipPitch).reflectedInertiaKgM2;
  const double extraNm = still.torqueNm[hip] - moving.torqueNm[hip];
  EXPECT_GT(extraNm, accel * (pointMasses + rotor));
  EXPECT_LT(extraNm, accel * (pointMasses + ownMax + rotor));
}

TEST(SwingTorque, TheTableIIKickReportsItsSwingMotorsAndStaysUnderTheirLine) {
  const double r = test::kickConfig().ballRadiusM;
  const KickRequest q{Eigen::Vector3d(0.15, -0.05, r), Eigen::Vector3d(2.0, 0.6, r)};
  const KickPlanResult plan = planKick(test::realKickBody(), test::kickConfig(), q);
  ASSERT_TRUE(plan.ok()) << plan.message;
  const KickDiagnostics& d = plan.kick.diagnostics;
  EXPECT_GT(d.maxMotorLoad, 0.1);  // the swing is judged at all
  EXPECT_LT(d.maxMotorLoad, 1.0);
  EXPECT_EQ(lola::name(d.motorLoadJoint).front(), 'R');  // a joint of the swing (right) leg
  const nlohmann::json motor = planSummary(q, plan)["swing_motor"];
  EXPECT_DOUBLE_EQ(motor["max_load"].get<double>(), d.maxMotorLoad);
}

TEST(SwingTorque, ASwingFasterThanItsMotorsIsRefusedNamingTheJoint) {
  // A pass on Table II's ball at 1.20 m/s at contact (2.4 m by the ball model before the servo
  // lead's calibration), searched from cold (planKick refuses it before searching, as longer
  // than the fastest kick): every joint is under its no-load speed, but RHipPitch, at 5.7 of
  // its 6.4 rad/s, has too little torque left to swing the leg.
  const KickConfig& c = test::kickConfig();
  const double r = c.ballRadiusM;
  KickRequest q{Eigen::Vector3d(0.15, -0.05, r), Eigen::Vector3d(2.0, 0.6, r)};
  q.passDistanceM = c.ball.distanceM(1.20);
  KickSearchStats stats;
  const KickPlanResult plan = planKickColdStart(test::realKickBody(), c, q, stats);
  const KickDiagnostics& d = plan.kick.diagnostics;
  EXPECT_LE(d.maxSpeedRatio, 1.0);
  EXPECT_GT(d.maxMotorLoad, 1.0);
  ASSERT_EQ(plan.reason, KickRefusal::MotorTorque) << plan.message;
  EXPECT_EQ(refusalName(plan.reason), "motor-torque");
  EXPECT_EQ(d.motorLoadJoint, lola::Joint::RHipPitch);
  EXPECT_NE(plan.message.find("RHipPitch would need"), std::string::npos) << plan.message;
  EXPECT_EQ(plan.kick.trajectory, nullptr);
}

}  // namespace
}  // namespace naokick::kick

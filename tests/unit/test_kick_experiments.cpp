// The paper's experiments as plan tests: the ball at [0.15, −0.05] kicked toward p_Tx = 1.7 with
// p_Ty from −0.05 to 0.55, and the target [1.7, 0.55] with the ball on a 3 × 3 grid; each also
// mirrored for the left leg. Every case is executed (meeting every requirement) or refused with
// its reason; mirrored cases give mirrored results. Prints the table docs/kick.md shows.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

#include "kick_fixture.hpp"
#include "naokick/kick/whole_body_kick.hpp"
#include "naokick/model/stand_posture.hpp"

namespace naokick::kick {
namespace {

/// The real robot, the stand and the speed fraction the module plans with.
KickBody realBody() { return test::realKickBody(); }
/// The model made exactly mirror-symmetric: nao_v6.yaml's head has its CoM 1.46 mm to the left
/// (the only asymmetric link) and joints.yaml's leg limits differ by up to 0.01 rad between the
/// legs, which makes the real robot's mirrored kicks differ slightly.
const model::Robot& symmetricRobot() {
  static const model::Robot robot = [] {
    model::Robot m = test::realRobot();
    m.model.head.comM.y() = 0.0;
    m.model.neck.comM.y() = 0.0;
    m.model.torso.comM.y() = 0.0;
    // joints.yaml's limits differ slightly between the legs (the real robot's): mirror the left.
    using J = lola::Joint;
    const auto mirror = [&m](J left, J right, bool roll) {
      auto& l = m.limits[lola::index(left)];
      auto& r = m.limits[lola::index(right)];
      r.minRad = roll ? -l.maxRad : l.minRad;
      r.maxRad = roll ? -l.minRad : l.maxRad;
      r.speedRadPerS = l.speedRadPerS;
    };
    mirror(J::LHipRoll, J::RHipRoll, true);
    mirror(J::LHipPitch, J::RHipPitch, false);
    mirror(J::LKneePitch, J::RKneePitch, false);
    mirror(J::LAnklePitch, J::RAnklePitch, false);
    mirror(J::LAnkleRoll, J::RAnkleRoll, true);
    m.standRad = model::standPosture(m.model, m.limits, test::realConfig().stand.postureRad);
    return m;
  }();
  return robot;
}
KickBody symmetricConfig() {
  return {symmetricRobot(), symmetricRobot().standRad, test::realConfig().safety.speedFraction,
          test::realConfig().servoLeadS};
}
const KickConfig& kickConfig() {
  static const KickConfig c =
      loadKickConfig(std::filesystem::path(NAOKICK_CONFIG_DIR) / "kick.yaml");
  return c;
}

constexpr int kExecutedAtLeast = 22;  // 24 of 32 today (docs/kick.md)

struct Case {
  std::string name;
  Eigen::Vector2d ball;
  Eigen::Vector2d target;
};

std::vector<Case> paperCases() {
  std::vector<Case> out;
  for (double ty : {-0.05, 0.05, 0.15, 0.25, 0.35, 0.45, 0.55}) {
    out.push_back({fmt::format("p_Ty {:+.2f}", ty), {0.15, -0.05}, {1.7, ty}});
  }
  for (double bx : {0.12, 0.15, 0.18}) {
    for (double by : {-0.08, -0.05, -0.02}) {
      out.push_back({fmt::format("ball ({:.2f}, {:+.2f})", bx, by), {bx, by}, {1.7, 0.55}});
    }
  }
  return out;
}

KickPlanResult plan(const Eigen::Vector2d& ball, const Eigen::Vector2d& target,
                    const KickBody& body = realBody()) {
  const double r = kickConfig().ballRadiusM;
  const KickRequest q{Eigen::Vector3d(ball.x(), ball.y(), r),
                      Eigen::Vector3d(target.x(), target.y(), r)};
  return planKick(body, kickConfig(), q);
}

std::string row(const std::string& name, const KickPlanResult& r, double ms) {
  const KickDiagnostics& d = r.kick.diagnostics;
  const bool ok = r.ok();
  return fmt::format("| {} | {:.1f}° | {} | {} | {} | {} | {} | {} | {:.0f} |", name,
                     r.kick.geometry.thetaRad * 180.0 / std::numbers::pi,
                     r.kick.supportLeg == Side::Left ? "right" : "left",
                     ok ? "executed" : "refused", ok ? "—" : r.message,
                     ok ? fmt::format("{:.1f} mm", d.minComMarginM * 1e3) : "—",
                     ok ? fmt::format("{:.1f} mm", d.minSoleGapM * 1e3) : "—",
                     ok ? fmt::format("{:.2f}", d.maxSpeedRatio) : "—", ms);
}

void expectRequirementsMet(const KickPlanResult& r) {
  const KickDiagnostics& d = r.kick.diagnostics;
  EXPECT_GE(d.minComMarginM, kickConfig().comMarginM);
  EXPECT_GE(d.minSoleGapM, kickConfig().footClearanceM);
  EXPECT_GE(d.minGroundClearanceM, 0.0);
  EXPECT_LE(d.maxSpeedRatio, 1.0);
  EXPECT_LE(d.contactErrorM, 0.002);
  EXPECT_LE(d.contactNormalErrorRad, 0.5 * std::numbers::pi / 180.0);
  ASSERT_NE(r.kick.trajectory, nullptr);
  EXPECT_EQ(r.kick.trajectory->size(), d.ticks);
}

TEST(KickExperiments, EveryPaperCaseAndItsMirrorIsExecutedOrRefusedWithItsReason) {
  std::vector<std::string> table{
      "| case (ball → target) | θ | leg | result | reason | smallest CoM margin | sole gap | "
      "speed ratio | plan ms |",
      "|---|---|---|---|---|---|---|---|---|"};
  int executed = 0;
  int cases = 0;
  const Eigen::Vector2d flip(1.0, -1.0);
  for (const Case& c : paperCases()) {
    SCOPED_TRACE(c.name);
    const auto t0 = std::chrono::steady_clock::now();
    const KickPlanResult right = plan(c.ball, c.target);
    const auto t1 = std::chrono::steady_clock::now();
    const KickPlanResult left = plan(c.ball.cwiseProduct(flip), c.target.cwiseProduct(flip));
    const auto t2 = std::chrono::steady_clock::now();
    const auto ms = [](auto a, auto b) {
      return std::chrono::duration<double, std::milli>(b - a).count();
    };
    table.push_back(row(c.name, right, ms(t0, t1)));
    table.push_back(row(c.name + " mirrored", left, ms(t1, t2)));
    EXPECT_EQ(right.kick.geometry.kickingLeg, Side::Right);
    EXPECT_EQ(left.kick.geometry.kickingLeg, Side::Left);
    EXPECT_EQ(right.kick.supportLeg, Side::Left);
    EXPECT_EQ(left.kick.supportLeg, Side::Right);
    EXPECT_NEAR(right.kick.geometry.thetaRad, -left.kick.geometry.thetaRad, 1e-9);
    for (const KickPlanResult* r : {&right, &left}) {
      ++cases;
      if (r->ok()) {
        ++executed;
        expectRequirementsMet(*r);
      } else {
        EXPECT_NE(r->reason, KickRefusal::None);
        EXPECT_FALSE(r->message.empty());
        EXPECT_EQ(r->kick.trajectory, nullptr);
      }
    }
  }
  for (const std::string& line : table) std::cout << line << "\n";
  std::cout << fmt::format("{} of {} cases executed\n", executed, cases);
  // What the search finds today; a regression that loses cases shows here.
  EXPECT_GE(executed, kExecutedAtLeast);
}

/// With the model made symmetric, a mirrored request gets the mirrored kick: the same result,
/// the same margins, the other leg (the search takes the same path on both sides).
TEST(KickExperiments, MirroredRequestsGiveMirroredResultsOnASymmetricModel) {
  const Eigen::Vector2d flip(1.0, -1.0);
  for (const Case& c : paperCases()) {
    SCOPED_TRACE(c.name);
    const KickPlanResult right = plan(c.ball, c.target, symmetricConfig());
    const KickPlanResult left =
        plan(c.ball.cwiseProduct(flip), c.target.cwiseProduct(flip), symmetricConfig());
    EXPECT_EQ(right.kick.supportLeg, Side::Left);
    EXPECT_EQ(left.kick.supportLeg, Side::Right);
    EXPECT_EQ(right.reason, left.reason) << right.message << " / " << left.message;
    const KickDiagnostics& a = right.kick.diagnostics;
    const KickDiagnostics& b = left.kick.diagnostics;
    EXPECT_NEAR(a.score, b.score, 1e-6);
    EXPECT_NEAR(a.minComMarginM, b.minComMarginM, 1e-6);
    EXPECT_NEAR(a.minSoleGapM, b.minSoleGapM, 1e-6);
    EXPECT_NEAR(a.maxSpeedRatio, b.maxSpeedRatio, 1e-6);
    EXPECT_NEAR(a.contactErrorM, b.contactErrorM, 1e-6);
    EXPECT_NEAR(right.kick.shape.comInwardM, left.kick.shape.comInwardM, 1e-9);
    EXPECT_NEAR(right.kick.shape.torsoLeanRad, left.kick.shape.torsoLeanRad, 1e-9);
    EXPECT_NEAR(right.kick.shape.swingRollRad, left.kick.shape.swingRollRad, 1e-9);
    EXPECT_EQ(right.offsetFound, left.offsetFound);
    EXPECT_NEAR(right.suggestedOffsetM.x(), left.suggestedOffsetM.x(), 1e-9);
    EXPECT_NEAR(right.suggestedOffsetM.y(), -left.suggestedOffsetM.y(), 1e-9);
    if (right.ok() && left.ok()) {
      const model::JointTrajectory& tr = *right.kick.trajectory;
      const model::JointTrajectory& tl = *left.kick.trajectory;
      ASSERT_EQ(tr.size(), tl.size());
      // RKneePitch of the right kick is LKneePitch of the left one, at every tick.
      for (std::size_t i = 0; i < tr.size(); ++i) {
        ASSERT_NEAR(tr[i][lola::Joint::RKneePitch], tl[i][lola::Joint::LKneePitch], 1e-6) << i;
        ASSERT_NEAR(tr[i][lola::Joint::RHipRoll], -tl[i][lola::Joint::LHipRoll], 1e-6) << i;
      }
    }
  }
}

}  // namespace
}  // namespace naokick::kick

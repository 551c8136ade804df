// The walk planned from the model: footsteps from a velocity, the CoM by ZMP preview, the legs
// by IK. Each requirement is recomputed here from the planned joints by forward kinematics.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include "naokick/config/config_dir.hpp"
#include "naokick/model/center_of_mass.hpp"
#include "naokick/model/forward_kinematics.hpp"
#include "naokick/walk/walk_plan.hpp"
#include "naokick/walk/zmp_preview.hpp"
#include "walk_fixture.hpp"

namespace naokick::walk {
namespace {

using model::Side;

using test::Fixture;
using test::fixture;
using test::soleGapM;

std::array<GroundPose, 2> standSoles() { return {GroundPose{0, 0.05, 0}, GroundPose{0, -0.05, 0}}; }

TEST(Footsteps, ForwardStepsAlternateRampAndCloseUpSideBySide) {
  const WalkConfig& c = fixture().walk;
  const FootstepPlan p = planFootsteps(velocityRequest(0.1, 0.0, 0.0, 3.0), c, standSoles());
  ASSERT_GE(p.steps.size(), 10u);
  for (std::size_t i = 1; i < p.steps.size(); ++i) {
    EXPECT_NE(p.steps[i].swing, p.steps[i - 1].swing) << i;
  }
  // The walk frame moved vx × (the time at speed, less the ramps' halves), and no further.
  EXPECT_GT(p.end.x, 0.1 * 3.0 - 0.1 * 0.1 / c.accelerationMps2 - 0.05);
  EXPECT_LT(p.end.x, 0.1 * 3.0);
  EXPECT_NEAR(p.end.y, 0.0, 1e-12);
  // The feet end where the stand puts them in the final frame.
  const Footstep& last = p.steps.back();
  EXPECT_NEAR(last.to.x, last.support.x, 1e-12);
  EXPECT_NEAR(last.to.y - last.support.y, last.swing == Side::Left ? 0.1 : -0.1, 1e-12);
  // Each foot's step grows by at most what the acceleration allows in a step.
  double lastLength = 0.0;
  for (const Footstep& s : p.steps) {
    const double length = s.to.x - s.from.x;
    EXPECT_LE(std::abs(length - lastLength), 2.0 * c.accelerationMps2 * c.stepS * c.stepS + 1e-9);
    lastLength = length;
  }
}

TEST(Footsteps, SidewaysAndTurningAreLedByTheFootOnThatSideAndTheFeetNeverCross) {
  const WalkConfig& c = fixture().walk;
  for (const WalkRequest& r :
       {velocityRequest(0.0, 0.08, 0.0, 3.0), velocityRequest(0.0, -0.08, 0.0, 3.0),
        velocityRequest(0.0, 0.0, 0.4, 3.0), velocityRequest(0.05, 0.05, -0.2, 3.0),
        velocityRequest(0.0, 0.0, c.turnRadPerS, 3.0),
        velocityRequest(0.0, 0.0, -c.turnRadPerS, 3.0)}) {
    const FootstepPlan p = planFootsteps(r, c, standSoles());
    EXPECT_EQ(p.steps.front().swing,
              r.vyMps > 0 || (r.vyMps == 0 && r.omegaRadPerS > 0) ? Side::Left : Side::Right);
    for (const Footstep& s : p.steps) {
      EXPECT_GT(soleGapM(s.support, s.to, s.swing), 0.01) << r.vyMps << " " << r.omegaRadPerS;
    }
  }
  const FootstepPlan turn = planFootsteps(velocityRequest(0.0, 0.0, 0.4, 3.0), c, standSoles());
  EXPECT_GT(turn.end.yaw, 0.4 * 3.0 * 0.7);
  EXPECT_LT(turn.end.yaw, 0.4 * 3.0 + 1e-9);
}

TEST(Footsteps, RequestsPastTheLimitsAreRefusedByName) {
  const WalkConfig& c = fixture().walk;
  EXPECT_EQ(requestRefusal(velocityRequest(0.1, 0, 0, 3), c), "");
  EXPECT_NE(requestRefusal(velocityRequest(1.0, 0, 0, 3), c).find("limits.forward_mps"),
            std::string::npos);
  EXPECT_NE(requestRefusal(velocityRequest(-1.0, 0, 0, 3), c).find("limits.backward_mps"),
            std::string::npos);
  EXPECT_NE(requestRefusal(velocityRequest(0, 1.0, 0, 3), c).find("limits.sideways_mps"),
            std::string::npos);
  EXPECT_NE(requestRefusal(velocityRequest(0, 0, 9.0, 3), c).find("limits.turn_rad_per_s"),
            std::string::npos);
  EXPECT_NE(requestRefusal(velocityRequest(c.forwardMps, c.sidewaysMps, 0, 3), c).find("ellipse"),
            std::string::npos);
  EXPECT_NE(requestRefusal(velocityRequest(0.1, 0, 0, 60), c).find("longest_walk_s"),
            std::string::npos);
  EXPECT_NE(requestRefusal(velocityRequest(NAN, 0, 0, 3), c).find("finite"), std::string::npos);
}

TEST(Footsteps, AWalkToEndsOnItsTargetInsideTheLimitsWithTheFeetApart) {
  const WalkConfig& c = fixture().walk;
  constexpr double kDeg = std::numbers::pi / 180.0;
  for (const GroundPose& to : {GroundPose{0.5, 0.2, 45 * kDeg}, GroundPose{-0.3, -0.1, -90 * kDeg},
                               GroundPose{0.0, 0.0, 170 * kDeg}, GroundPose{1.2, -0.4, 0.0}}) {
    const FootstepPlan p = planFootsteps(walkToRequest(to), c, standSoles());
    EXPECT_NEAR(p.end.x, to.x, 1e-4);
    EXPECT_NEAR(p.end.y, to.y, 1e-4);
    EXPECT_NEAR(p.end.yaw, to.yaw, 1e-3);
    for (const Footstep& s : p.steps) {
      EXPECT_GT(soleGapM(s.support, s.to, s.swing), 0.01) << to.x << " " << to.y;
      // A foot's step, seen from where it was: at most twice a step's advance at the limits.
      const Eigen::Vector2d d =
          Eigen::Rotation2Dd(-s.from.yaw) * Eigen::Vector2d(s.to.x - s.from.x, s.to.y - s.from.y);
      EXPECT_LE(std::abs(d.x()), 2.0 * c.stepS * std::max(c.forwardMps, c.backwardMps) + 0.02);
      EXPECT_LE(std::abs(s.to.yaw - s.from.yaw), 2.0 * c.stepS * c.turnRadPerS + 1e-9);
    }
  }
  EXPECT_NE(requestRefusal(walkToRequest({5.0, 0.0, 0.0}), c).find("farther"), std::string::npos);
  EXPECT_NE(requestRefusal(walkToRequest({NAN, 0.0, 0.0}), c).find("finite"), std::string::npos);
  EXPECT_NE(requestRefusal(walkToRequest({0.0, 0.0, 4.0}), c).find("180"), std::string::npos);
}

TEST(WalkPlan, TheTrajectoryCarriesWalkYamlsStanceBalanceSwitch) {
  Fixture f;
  for (bool on : {false, true}) {
    f.walk.stanceBalance = on;
    const WalkPlan p = planWalk(f.body(), f.walk, velocityRequest(0.1, 0, 0, 1.0));
    ASSERT_TRUE(p.accepted) << p.message;
    EXPECT_EQ(p.trajectory->balanced(), on);
    const WalkPlan on2 = planWalkOn(f.body(), f.walk, p.boundaries[1], p.request);
    ASSERT_TRUE(on2.accepted) << on2.message;
    EXPECT_EQ(on2.trajectory->balanced(), on);
  }
  EXPECT_TRUE(fixture().walk.stanceBalance) << "walk.yaml ships with it on";
}

TEST(WalkPlan, AWalkToIsPlannedAndItsOdometryIsTheTarget) {
  const Fixture& f = fixture();
  const WalkPlan p = planWalk(f.body(), f.walk, walkToRequest({0.4, 0.15, 0.6}));
  ASSERT_TRUE(p.accepted) << p.message;
  EXPECT_NEAR(p.odometry().x, 0.4, 1e-4);
  EXPECT_NEAR(p.odometry().y, 0.15, 1e-4);
  EXPECT_NEAR(p.odometry().yaw, 0.6, 1e-3);
  EXPECT_GT(p.diagnostics.minZmpMarginM, 0.005);
  // The summary names the pose asked for, in degrees, not a velocity of zeros.
  const nlohmann::json j = walkSummary(p);
  ASSERT_TRUE(j["request"].contains("to")) << j["request"].dump();
  EXPECT_NEAR(j["request"]["to"][2].get<double>(), 0.6 * 180.0 / std::numbers::pi, 1e-9);
  EXPECT_FALSE(j["request"].contains("vx_mps"));
}

TEST(ZmpPreview, TheCartTablesZmpFollowsAStepAndTheComComesToRestOverIt) {
  const PreviewGains g = previewGains(0.012, 0.26, 100, {});
  std::vector<double> ref(400, 0.0);
  for (std::size_t k = 100; k < ref.size(); ++k) ref[k] = 0.05;
  const std::vector<Eigen::Vector3d> com = comForZmp(g, ref, 0.0);
  // It moves before the step (it sees it coming) and ends over it, at rest.
  EXPECT_GT(com[95].x(), 0.001);
  EXPECT_NEAR(com.back().x(), 0.05, 1e-4);
  EXPECT_NEAR(com.back().y(), 0.0, 1e-3);
  double worst = 0.0;
  for (std::size_t k = 0; k < ref.size(); ++k) {
    if (k < 90 || k > 110) worst = std::max(worst, std::abs(zmpOf(g, com[k]) - ref[k]));
  }
  EXPECT_LT(worst, 0.005);
}

/// The soles of pose q in the start frame, with the torso placed so that `support` is where
/// `supportSole` says (the planned support sole).
std::array<Eigen::Isometry3d, 2> solesOf(const model::JointAngles& q, Side support,
                                         const Eigen::Isometry3d& supportSole) {
  const model::RobotModel& m = fixture().robot.model;
  const Eigen::Isometry3d torso =
      supportSole * model::soleInTorso(m, support, model::legAngles(q, support)).inverse();
  return {torso * model::soleInTorso(m, Side::Left, model::legAngles(q, Side::Left)),
          torso * model::soleInTorso(m, Side::Right, model::legAngles(q, Side::Right))};
}

TEST(WalkPlan, ForwardWalkStartsAndEndsOnTheStandInsideTheJointsAndTheSupportSole) {
  const Fixture& f = fixture();
  const WalkPlan p = planWalk(f.body(), f.walk, velocityRequest(0.1, 0.0, 0.0, 3.0));
  ASSERT_TRUE(p.accepted) << p.message;
  const model::JointTrajectory& t = *p.trajectory;
  ASSERT_GT(t.size(), 300u);
  for (std::size_t i = 0; i < lola::kJointCount; ++i) {
    EXPECT_EQ(t.front()[i], f.motion.stand.postureRad[i]);
    EXPECT_EQ(t.back()[i], f.motion.stand.postureRad[i]);
  }
  std::size_t single = 0;
  for (std::size_t k = 1; k < t.size(); ++k) {
    for (std::size_t i = 0; i < lola::kJointCount; ++i) {
      const model::JointLimit& lim = f.robot.limits[i];
      EXPECT_TRUE(lim.contains(t[k][i])) << k << " " << i;
      EXPECT_LE(std::abs(t[k][i] - t[k - 1][i]), lim.maxStepRad(f.motion.safety.speedFraction))
          << k << " " << lola::name(static_cast<lola::Joint>(i));
    }
    if (t.support(k) != model::Support::Both) ++single;
  }
  EXPECT_GT(single, t.size() / 2);
  EXPECT_GT(p.diagnostics.minZmpMarginM, 0.01);
  EXPECT_LT(p.diagnostics.maxComErrorM, 1e-4);
  EXPECT_LT(p.diagnostics.maxSoleYawErrorRad, 1e-6);
  EXPECT_NEAR(p.odometry().x, p.footsteps.end.x, 0.0);
  EXPECT_GT(p.odometry().x, 0.2);
}

TEST(WalkPlan, EveryFootstepIsMetByTheJointsAndTheSwingSoleClearsTheGround) {
  const Fixture& f = fixture();
  const WalkPlan p = planWalk(f.body(), f.walk, velocityRequest(0.0, 0.05, 0.3, 2.4));
  ASSERT_TRUE(p.accepted) << p.message;
  const model::JointTrajectory& t = *p.trajectory;
  // Walk the plan's single-support runs: at the end of each, the swing sole (by FK from the
  // planned support sole) is where its footstep lands, and in the middle it is lifted.
  std::size_t step = 0;
  std::size_t k = 1;
  while (k < t.size() && step < p.footsteps.steps.size()) {
    while (k < t.size() && t.support(k) == model::Support::Both) ++k;
    const std::size_t begin = k;
    while (k < t.size() && t.support(k) != model::Support::Both) ++k;
    if (begin == k) break;
    const Footstep& s = p.footsteps.steps[step++];
    const Side support = model::otherSide(s.swing);
    const std::size_t sw = s.swing == Side::Left ? 0 : 1;
    const auto mid = solesOf(t[(begin + k) / 2], support, s.support.isometry());
    EXPECT_GT(mid[sw].translation().z(), 0.5 * f.walk.stepHeightM) << step;
    const auto end = solesOf(t[k - 1], support, s.support.isometry());
    EXPECT_LT((end[sw].translation() - s.to.isometry().translation()).norm(), 1e-6) << step;
    // The shared HipYawPitch: the swing sole's yaw is met up to what the plan reports.
    EXPECT_NEAR(std::atan2(end[sw].linear()(1, 0), end[sw].linear()(0, 0)), s.to.yaw,
                p.diagnostics.maxSoleYawErrorRad + 1e-9);
  }
  EXPECT_EQ(step, p.footsteps.steps.size());
  EXPECT_LT(p.diagnostics.maxSoleYawErrorRad, 0.02);
}

TEST(WalkPlan, AWalkTooLongForATrajectoryOrPastTheLimitsIsRefusedAndGivesNoTrajectory) {
  const Fixture& f = fixture();
  WalkConfig c = f.walk;
  c.longestWalkS = 30.0;  // past what walk.yaml may say, to reach the trajectory's capacity
  const WalkPlan tooLong = planWalk(f.body(), c, velocityRequest(0.1, 0.0, 0.0, 17.0));
  EXPECT_FALSE(tooLong.accepted);
  EXPECT_NE(tooLong.message.find("do not fit"), std::string::npos) << tooLong.message;
  EXPECT_EQ(tooLong.trajectory, nullptr);
  const WalkPlan tooFast = planWalk(f.body(), f.walk, velocityRequest(1.0, 0.0, 0.0, 2.0));
  EXPECT_FALSE(tooFast.accepted);
  EXPECT_EQ(tooFast.trajectory, nullptr);
}

TEST(WalkConfig, AMissingOrImpossibleFigureIsNamed) {
  const auto dir = std::filesystem::temp_directory_path() / "naokick-walk-config";
  std::filesystem::create_directories(dir);
  std::ifstream in(std::filesystem::path(NAOKICK_CONFIG_DIR) / "walk.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto bad = text.replace(text.find("step_s: 0.30"), 12, "step_s: 3.0");
  std::ofstream(dir / "walk.yaml") << bad;
  try {
    (void)loadWalkConfig(dir / "walk.yaml");
    FAIL() << "a 3 s step was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("gait.step_s"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace naokick::walk

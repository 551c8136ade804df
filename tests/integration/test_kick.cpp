// The paper's Table II kick, executed: naokick plans it, stands on the chest press, plays it
// through the loop against fakelola --echo and sits down (--once). The recording of what
// crossed the socket is then checked with the model: FK of the *commanded* joints.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "loop_run.hpp"
#include "naokick/kick/foot_contact.hpp"
#include "naokick/kick/sole_clearance.hpp"
#include "naokick/kick/whole_body_kick.hpp"
#include "naokick/model/center_of_mass.hpp"
#include "naokick/model/support_polygon.hpp"
#include "naokick/motion/motion_config.hpp"
#include "played_trajectory.hpp"

namespace naokick::test {
namespace {

using namespace std::chrono_literals;
namespace kin = model;
constexpr double kDeg = std::numbers::pi / 180.0;

TEST(Kick, TableTwoIsPlannedExecutedThroughTheLoopAndMeetsTheBall) {
  const auto robot = std::make_unique<model::Robot>(model::loadRobot(NAOKICK_CONFIG_DIR));
  const auto cfg =
      std::make_unique<motion::MotionConfig>(motion::loadMotionConfig(*robot, NAOKICK_CONFIG_DIR));
  const kick::KickConfig kickCfg = kick::loadKickConfig(fs::path(NAOKICK_CONFIG_DIR) / "kick.yaml");
  kick::KickRequest request;
  request.ballInRobotM = Eigen::Vector3d(0.15, -0.05, kickCfg.ballRadiusM);
  request.targetInRobotM = Eigen::Vector3d(2.0, 0.6, kickCfg.ballRadiusM);
  const kick::KickPlanResult plan =
      kick::planKick({*robot, cfg->stand.postureRad, cfg->safety.speedFraction, cfg->servoLeadS},
                     kickCfg, request);
  ASSERT_TRUE(plan.ok()) << plan.message;
  const model::JointTrajectory& traj = *plan.kick.trajectory;
  const kick::KickDiagnostics& diag = plan.kick.diagnostics;

  const fs::path dir = scratchDir("kick");
  const fs::path sock = dir / "lola.sock";
  ChildProcess fake(
      {NAOKICK_FAKELOLA, "--echo", "--socket", sock.string(), "--press-chest-at", "50",
       "--exit-on-disconnect", "--frames", "6000", "--record", (dir / "fake.framelog").string(),
       "--report", (dir / "fake.json").string(), "--config", NAOKICK_CONFIG_DIR},
      (dir / "fake.txt").string());
  ASSERT_TRUE(waitForSocket(sock, 5s));
  ChildProcess nao(
      {NAOKICK_BINARY, "--lola", sock.string(), "--kick-ball", "0.15,-0.05", "--kick-target",
       "2,0.6", "--once", "--report", (dir / "nao.json").string(), "--config", NAOKICK_CONFIG_DIR},
      (dir / "nao.txt").string());
  const auto naoExit = nao.waitFor(90s);
  ASSERT_TRUE(naoExit.has_value()) << readText(dir / "nao.txt");
  EXPECT_EQ(*naoExit, 0) << readText(dir / "nao.txt");
  ASSERT_TRUE(fake.waitFor(10s).has_value());

  const auto rep = readJsonFile(dir / "fake.json");
  const auto nrep = readJsonFile(dir / "nao.json");
  std::cout << "fakelola: missed " << rep["missed_cycles"] << ", latency "
            << rep["latency_us"].dump() << "\nnaokick kick: " << nrep["kick"].dump() << "\n";
  EXPECT_LE(rep["missed_cycles"].get<int>(), 2) << "0 expected; CI machines are shared";
  expectNoInvalidReplies(rep);
  EXPECT_EQ(nrep["kicks_played"].get<int>(), 1);
  EXPECT_EQ(nrep["safety"]["rate_limited"].get<int>(), 0)
      << "the plan never needed the speed filter";
  EXPECT_EQ(nrep["safety"]["clamped"].get<int>(), 0);

  const Recording rec = readRecording(dir / "fake.framelog");
  // Find the kick in the command stream by its contact pose, and check it command for command.
  std::size_t start = 0;
  ASSERT_TRUE(playedAsPlanned(rec, traj, diag.contactTick, start));

  // The world: {R} of the stand, in which the support sole stays put.
  const kin::RobotModel& m = robot->model;
  const kin::Side swing = kin::Side::Right;
  const kin::Side support = kin::Side::Left;
  const Eigen::Isometry3d torsoAtStand =
      kin::robotFrameInTorso(m, cfg->stand.postureRad).inverse(Eigen::Isometry);
  const Eigen::Isometry3d supportSole =
      torsoAtStand * kin::soleInTorso(m, support, kin::legAngles(cfg->stand.postureRad, support));
  auto torsoInWorld = [&](const model::JointAngles& q) {
    return supportSole *
           kin::soleInTorso(m, support, kin::legAngles(q, support)).inverse(Eigen::Isometry);
  };

  // The commands lead the plan for the servos (servo_lead.hpp): at t_k the swing hip is
  // commanded ahead of where the plan has it (it pitches forward, negative).
  const std::vector<model::JointAngles>& planned = plan.kick.plannedPoses;
  ASSERT_EQ(planned.size(), traj.size());
  ASSERT_GT(cfg->servoLeadS, 0.0);
  EXPECT_LT(traj[diag.contactTick][lola::Joint::RHipPitch],
            planned[diag.contactTick][lola::Joint::RHipPitch] - 0.01);
  // At t_k, FK of the planned joints puts the contour's contact point on p_Bc, facing K.
  {
    const model::JointAngles& q = planned[diag.contactTick];
    const Eigen::Isometry3d swingSole =
        torsoInWorld(q) * kin::soleInTorso(m, swing, kin::legAngles(q, swing));
    const kick::FootContact fc = kick::solveFootContact(
        m.footFront.contour, swing, swingSole.linear(), plan.kick.geometry.kickDirectionInRobot,
        kickCfg.contactHeightAboveSoleM);
    ASSERT_TRUE(fc.ok()) << fc.message;
    const double errorM =
        (swingSole * fc.contactInSoleM - plan.kick.geometry.ballContactInRobotM).norm();
    std::cout << "contact: " << errorM * 1e3 << " mm from p_Bc, normal "
              << fc.normalToKickRad / kDeg << " deg off K\n";
    EXPECT_LT(errorM, 0.002);
    EXPECT_LT(fc.normalToKickRad, 0.5 * kDeg);
  }
  // Single support (traction to the end of wrap-up), planned: CoM ≥ 10 mm inside the support sole,
  // the soles ≥ 10 mm apart.
  const std::size_t ssBegin =
      start + diag.phaseStart[static_cast<std::size_t>(kick::Phase::Traction)];
  const std::size_t ssEnd = start + diag.phaseStart[static_cast<std::size_t>(kick::Phase::Return)];
  double minCom = 1.0;
  double minGap = 1.0;
  for (std::size_t k = ssBegin; k < ssEnd; ++k) {
    const model::JointAngles& q = planned[k - start];
    const Eigen::Vector3d com = kin::comInSole(m, q, support);
    minCom = std::min(minCom, kin::soleEdgeMarginM(m.sole, support, com.head<2>()));
    const Eigen::Isometry3d swingSole =
        torsoInWorld(q) * kin::soleInTorso(m, swing, kin::legAngles(q, swing));
    minGap = std::min(minGap, kick::soleGapM(m.sole, support, supportSole, swing, swingSole));
  }
  std::cout << "single support: smallest CoM margin " << minCom * 1e3 << " mm, soles "
            << minGap * 1e3 << " mm apart\n";
  EXPECT_GE(minCom, kickCfg.comMarginM - 1e-6);
  EXPECT_GE(minGap, kickCfg.footClearanceM - 1e-6);
  // No commanded joint faster than it can move, over the whole run.
  for (std::size_t k = 1; k < rec.commands.size(); ++k) {
    for (std::size_t i = 0; i < lola::kJointCount; ++i) {
      ASSERT_LE(std::abs(rec.commands[k].position[i] - rec.commands[k - 1].position[i]),
                robot->limits[i].speedRadPerS * lola::kCycleS + 1e-5)
          << lola::kJointNames[i] << " at command " << k;
    }
  }
  // The robot ends the kick standing: the last kick command is the stand, and the body
  // (3 frames of latency later) is back on it within 1°.
  const std::size_t end = start + traj.size() - 1;
  EXPECT_LT(maxDifference(rec.commands[end].position, cfg->stand.postureRad), 1e-5);
  ASSERT_LT(end + 4, rec.sensors.size());
  for (std::size_t i = 0; i < lola::kJointCount; ++i) {
    if (!lola::isLegJoint(static_cast<lola::Joint>(i))) continue;
    EXPECT_NEAR(rec.sensors[end + 4].position[i], cfg->stand.postureRad[i], kDeg)
        << lola::kJointNames[i];
  }
}

}  // namespace
}  // namespace naokick::test

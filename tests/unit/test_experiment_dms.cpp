// naokick-tool experiment --dms: naokick is given the DMS's estimates, fakelola the true ball; a
// real rendered frame through the real detector and DMS networks lands on the ball, and another
// on the pole standing on the target; a ball or pole the DMS cannot place is a named failed
// trial; the DMS errors in the summary, JSON and text.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>

#include "naokick/experiment/experiment_dms.hpp"
#include "naokick/experiment/experiment_report.hpp"
#include "naokick/experiment/experiment_stats.hpp"
#include "naokick/experiment/experiment_trial.hpp"
#include "naokick/vision/dms_config.hpp"

namespace naokick::tool {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

bool has(const std::vector<std::string>& argv, const std::string& arg) {
  return std::find(argv.begin(), argv.end(), arg) != argv.end();
}

TrialSpec table2Spec() {
  TrialSpec s;
  s.index = 4;
  s.nominalBallM = {0.15, -0.05};
  s.targetM = {2.0, 0.6};
  s.placementErrorM = {0.001, -0.002};
  s.thetaDeg = 0.0;  // K = +x: the offset across K is its y
  s.dir = "/tmp/trial-004";
  s.fakelola = "/bin/fakelola";
  s.naokick = "/bin/naokick";
  s.configDir = "/cfg";
  return s;
}

// The renderer undistorts its pixel grid once: one estimator for the tests that need the real one.
class ExperimentDmsFrame : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { estimator_ = std::make_unique<DmsEstimator>(NAOKICK_CONFIG_DIR); }
  static void TearDownTestSuite() { estimator_.reset(); }
  static std::unique_ptr<DmsEstimator> estimator_;
};
std::unique_ptr<DmsEstimator> ExperimentDmsFrame::estimator_;

TEST(ExperimentDms, NaokickPlansForTheDmsBallAndFakelolaGetsTheTrueOne) {
  TrialSpec s = table2Spec();
  EXPECT_EQ(s.plannedBallM(), s.nominalBallM);  // without --dms: the nominal ball
  s.dmsBallM = Eigen::Vector2d(0.1512, -0.0519);
  const auto n = naokickCommand(s, "/tmp/x.sock");
  const auto f = fakelolaCommand(s, "/tmp/x.sock");
  EXPECT_TRUE(has(n, fmt::format("--kick-ball={},{}", 0.1512, -0.0519)));
  EXPECT_FALSE(has(n, "--kick-ball=0.15,-0.05"));
  EXPECT_TRUE(has(n, "--kick-target=2,0.6"));  // without the DMS's target: the given one
  EXPECT_TRUE(has(f, fmt::format("--ball={},{}", 0.15 + 0.001, -0.05 - 0.002)));
  s.dmsTargetM = Eigen::Vector2d(1.987, 0.6123);
  const auto withTarget = naokickCommand(s, "/tmp/x.sock");
  EXPECT_TRUE(has(withTarget, fmt::format("--kick-target={},{}", 1.987, 0.6123)));
  EXPECT_FALSE(has(withTarget, "--kick-target=2,0.6"));
  const TrialRecord r = notRunTrial(s, "x", "");
  EXPECT_NEAR(r.dmsTargetErrorM.x(), 1.987 - 2.0, 1e-12);
  EXPECT_NEAR(r.dmsTargetErrorM.y(), 0.6123 - 0.6, 1e-12);
  EXPECT_NEAR(trialJson(r)["dms_target_m"][1].get<double>(), 0.6123, 1e-15);
  EXPECT_TRUE(trialJson(notRunTrial(table2Spec(), "x", ""))["dms_target_m"].is_null());
}

TEST(ExperimentDms, ATrialRecordsTheEstimateItsErrorAndTheOffsetFromThePlan) {
  TrialSpec s = table2Spec();
  s.dmsBallM = Eigen::Vector2d(0.1512, -0.0519);
  const TrialRecord r = notRunTrial(s, "x", "");
  EXPECT_NEAR(r.dmsBallM.x(), 0.1512, 1e-15);
  EXPECT_NEAR(r.dmsErrorM.x(), 0.1512 - 0.151, 1e-12);
  EXPECT_NEAR(r.dmsErrorM.y(), -0.0519 + 0.052, 1e-12);
  EXPECT_NEAR(r.lateralM, -(-0.0519 + 0.052), 1e-12);  // placed − planned, across K = +x
  const nlohmann::json j = trialJson(r);
  ASSERT_TRUE(j["dms_ball_m"].is_array());
  EXPECT_NEAR(j["dms_error_m"][1].get<double>(), 0.0001, 1e-12);

  const TrialRecord plain = notRunTrial(table2Spec(), "x", "");  // no --dms
  EXPECT_TRUE(trialJson(plain)["dms_ball_m"].is_null());
  EXPECT_TRUE(trialJson(plain)["dms_error_m"].is_null());
  EXPECT_NEAR(plain.lateralM, -0.002, 1e-15);  // the placement error, as before
}

TEST(ExperimentDms, TheHeadPoseIsTheOneNaokickAutoStandsWith) {
  const std::filesystem::path cfg = NAOKICK_CONFIG_DIR;
  const vision::DmsConfig dms = vision::loadDmsConfig(cfg / "dms.yaml");
  const vision::DmsTask& task = dms.network(dms.ballNetworks.front()).task;
  ASSERT_FALSE(task.headPoseInput);  // config/dms.yaml: use: ball: [bottom_wide, …]
  const HeadPose h = autoKickHeadPose(dms, vision::loadDmsGeometry(cfg));
  EXPECT_DOUBLE_EQ(h.yawRad, task.headYawRad);
  EXPECT_DOUBLE_EQ(h.pitchRad, task.headPitchRad);
}

TEST(ExperimentDms, EveryTrialHasItsOwnReproducibleFrameSeed) {
  EXPECT_EQ(dmsFrameSeed(1, 3), dmsFrameSeed(1, 3));
  EXPECT_NE(dmsFrameSeed(1, 3), dmsFrameSeed(1, 4));
  EXPECT_NE(dmsFrameSeed(1, 3), dmsFrameSeed(2, 3));
  EXPECT_NE(dmsFrameSeed(1, 2), dmsFrameSeed(2, 1));
}

TEST_F(ExperimentDmsFrame, ARenderedBallAtTheTable2SpotIsPlacedWithinOneCentimetre) {
  const Eigen::Vector2d ball(0.15, -0.05);
  const DmsEstimate e = estimator_->ball(ball, dmsFrameSeed(1, 1));
  ASSERT_TRUE(e.ok()) << e.reason << ": " << e.message;
  EXPECT_EQ(e.network, "bottom_wide");
  EXPECT_FALSE(e.yuyv.empty());
  EXPECT_LT((e.groundM - ball).norm(), 0.01) << e.groundM.transpose();  // measured: 0.33 mm
  const DmsEstimate again = estimator_->ball(ball, dmsFrameSeed(1, 1));
  EXPECT_EQ(again.groundM, e.groundM);  // the same seed, the same frame
}

// The experiments' targets, 1.7–2.0 m ahead: the top camera's network (top_wide: [12.5, 7.0] mm
// std over its 6 m, docs/dms.md) places the pole's axis within 2 cm (measured 5–10 mm; 40 mm with
// the 425-pair weights of before), and the plan's θ within 0.5°.
TEST_F(ExperimentDmsFrame, APoleOnEachExperimentTargetIsPlacedWithinTwoCentimetres) {
  for (const Eigen::Vector2d& target :
       {Eigen::Vector2d(2.0, 0.6), Eigen::Vector2d(1.7, -0.05), Eigen::Vector2d(1.7, 0.55)}) {
    const DmsEstimate e = estimator_->target(target, dmsFrameSeed(~1ull, 1));
    ASSERT_TRUE(e.ok()) << e.reason << ": " << e.message;
    EXPECT_EQ(e.network, "top_wide");
    EXPECT_FALSE(e.yuyv.empty());
    EXPECT_LT((e.groundM - target).norm(), 0.02) << e.groundM.transpose();
    const Eigen::Vector2d ball(0.15, -0.05);
    const Eigen::Vector2d k = target - ball, kEst = e.groundM - ball;
    EXPECT_LT(std::abs(std::atan2(k.x() * kEst.y() - k.y() * kEst.x(), k.dot(kEst))), 0.5 * kDeg);
    std::printf("target (%.2f, %.2f) px (%.1f, %.1f): placed (%.4f, %.4f), error %+.1f, %+.1f mm\n",
                target.x(), target.y(), e.pixel.u, e.pixel.v, e.groundM.x(), e.groundM.y(),
                (e.groundM - target).x() * 1e3, (e.groundM - target).y() * 1e3);
  }
}

// The detector's base is the pole's foot nearest along the view direction: the estimate adds the
// radius along it, so without that step it would be about 5 cm short. A pole right of the first
// must move the estimate right (the estimate follows the pole, it is not one fixed answer).
TEST_F(ExperimentDmsFrame, TheEstimateIsThePolesAxisAndFollowsThePole) {
  const DmsEstimate a = estimator_->target({2.0, 0.6}, 7);
  const DmsEstimate b = estimator_->target({2.0, 0.3}, 7);
  ASSERT_TRUE(a.ok() && b.ok()) << a.message << b.message;
  EXPECT_NEAR(b.groundM.y() - a.groundM.y(), -0.3, 0.03);
  EXPECT_GT(b.pixel.u, a.pixel.u);  // image right = {R} right
}

TEST_F(ExperimentDmsFrame, APoleOutOfViewOrBesideAnotherIsANamedFailedTrial) {
  const DmsEstimate behind = estimator_->target({-2.0, 0.0}, 1);
  EXPECT_EQ(behind.reason, "dms-target-not-found");
  EXPECT_NE(behind.message.find("no pole found"), std::string::npos) << behind.message;
  // Far to the side: outside the top camera's view at head yaw 0.
  EXPECT_EQ(estimator_->target({1.0, 2.0}, 1).reason, "dms-target-not-found");
  EXPECT_EQ(summarize({notRunTrial(table2Spec(), behind.reason, behind.message)}, 19.36)
                .failures.at("dms-target-not-found"),
            1);
}

TEST_F(ExperimentDmsFrame, ABallOutsideTheCameraViewIsANamedFailedTrial) {
  const DmsEstimate e = estimator_->ball({-0.5, 0.0}, dmsFrameSeed(1, 1));  // behind
  EXPECT_EQ(e.reason, "dms-ball-not-found");
  EXPECT_EQ(e.message, "dms: ball not found in the rendered frame");
  const TrialRecord r = notRunTrial(table2Spec(), e.reason, e.message);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.naokickExit, -1);
  EXPECT_EQ(r.fakelolaExit, -1);
  EXPECT_EQ(summarize({r}, 19.36).failures.at("dms-ball-not-found"), 1);
}

TEST(ExperimentDms, AHeadPoseNoNetworkServesIsANamedFailure) {
  const DmsEstimator turned(NAOKICK_CONFIG_DIR, HeadPose{60.0 * kDeg, 25.0 * kDeg});
  const DmsEstimate e = turned.ball({0.15, -0.05}, 1);
  EXPECT_EQ(e.reason, "dms-no-network");
  EXPECT_NE(e.message.find("yaw 60.0 deg"), std::string::npos) << e.message;
  const DmsEstimate t = turned.target({2.0, 0.6}, 1);
  EXPECT_EQ(t.reason, "dms-no-target-network");
  EXPECT_NE(t.message.find("top camera at head yaw 60.0 deg"), std::string::npos) << t.message;
}

TEST(ExperimentDms, TheSummaryJsonAndTextCarryTheDmsError) {
  std::vector<TrialRecord> trials(3);
  for (int i = 0; i < 3; ++i) {
    trials[i].index = i + 1;
    trials[i].reason = "not-kicked";  // the DMS error counts whatever the kick did
    trials[i].dmsErrorM = {0.001 * i, -0.002};
    trials[i].dmsBallM = Eigen::Vector2d(0.15, -0.05) + trials[i].dmsErrorM;
    trials[i].lateralM = 0.002;
  }
  trials.push_back(notRunTrial(table2Spec(), "dms-ball-not-found", "dms: …"));
  const ExperimentSummary s = summarize(trials, 19.36);
  EXPECT_EQ(s.dmsEstimates, 3);
  EXPECT_NEAR(s.dmsErrorMeanM.x(), 0.001, 1e-15);
  EXPECT_NEAR(s.dmsErrorMeanM.y(), -0.002, 1e-15);
  EXPECT_NEAR(s.dmsErrorStdM.x(), 0.001, 1e-15);
  EXPECT_NEAR(s.dmsErrorStdM.y(), 0.0, 1e-15);
  EXPECT_NEAR(s.dmsLateralStdM, 0.0, 1e-15);

  ExperimentSetup e;
  e.setting = {"table2", "Table II", {0.15, -0.05}, {2.0, 0.6}};
  e.kicks = 4;
  e.thetaDeg = 19.36;
  e.dms = true;
  e.dmsHeadYawDeg = 0.0;
  e.dmsHeadPitchDeg = 25.0;
  const nlohmann::json j = experimentJson(e, s, trials, true);
  EXPECT_TRUE(j["dms"].get<bool>());
  EXPECT_NEAR(j["dms_error_mean_mm"][0].get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(j["dms_error_std_mm"][0].get<double>(), 1.0, 1e-12);
  EXPECT_EQ(j["dms_head_deg"][1].get<double>(), 25.0);
  EXPECT_EQ(j["dms_estimates"].get<int>(), 3);
  const std::string text = experimentText(j);
  EXPECT_NE(text.find("dms: naokick planned for the ball the DMS placed"), std::string::npos);
  EXPECT_NE(text.find("+1.00 ± 1.00 / -2.00 ± 0.00 mm"), std::string::npos) << text;
  EXPECT_NE(sweepMarkdown("table2", {j}).find("| +1.00 ± 1.00 / -2.00 ± 0.00 |"),
            std::string::npos);

  // The target's error and the plan's θ, when the target came from the DMS too.
  for (int i = 0; i < 3; ++i) {
    trials[i].dmsTargetErrorM = {-0.010 - 0.01 * i, 0.004};
    trials[i].planThetaDeg = 19.36 + 0.1 * (i + 1);
  }
  const ExperimentSummary st = summarize(trials, 19.36);
  EXPECT_EQ(st.dmsTargetEstimates, 3);
  EXPECT_NEAR(st.dmsTargetErrorMeanM.x(), -0.020, 1e-15);
  EXPECT_NEAR(st.dmsTargetErrorStdM.x(), 0.010, 1e-15);
  EXPECT_NEAR(st.planThetaErrorMeanDeg, 0.2, 1e-12);
  EXPECT_NEAR(st.planThetaErrorStdDeg, 0.1, 1e-12);
  EXPECT_EQ(text.find("dms target: the pole"), std::string::npos);  // e.dmsTarget false
  EXPECT_NE(text.find("dms target: given"), std::string::npos) << text;
  e.dmsTarget = true;
  const nlohmann::json jt = experimentJson(e, st, trials, true);
  EXPECT_TRUE(jt["dms_target"].get<bool>());
  EXPECT_NEAR(jt["dms_target_error_mean_mm"][0].get<double>(), -20.0, 1e-9);
  EXPECT_NEAR(jt["plan_theta_error_mean_deg"].get<double>(), 0.2, 1e-12);
  const std::string textT = experimentText(jt);
  EXPECT_NE(textT.find("error x / y: -20.00 ± 10.00 / +4.00 ± 0.00 mm"), std::string::npos)
      << textT;
  EXPECT_NE(textT.find("the plan's theta against theta: +0.20 ± 0.10 deg"), std::string::npos)
      << textT;
  const std::string md = sweepMarkdown("table2", {jt});
  EXPECT_NE(md.find("| -20.00 ± 10.00 / +4.00 ± 0.00 | +0.20 |"), std::string::npos) << md;
  EXPECT_NE(md.find("ball and target planned from the DMS"), std::string::npos) << md;

  e.dms = false;
  e.dmsTarget = false;
  const nlohmann::json plain = experimentJson(e, summarize({}, 19.36), {}, true);
  EXPECT_FALSE(plain["dms"].get<bool>());
  EXPECT_TRUE(plain["dms_error_mean_mm"].is_null());
  EXPECT_EQ(experimentText(plain).find("dms:"), std::string::npos);
}

}  // namespace
}  // namespace naokick::tool

// naokick-tool experiment --dms: naokick is given the DMS's estimate, fakelola the true ball; a
// real rendered frame through the real detector and DMS networks lands on the ball; a ball the
// DMS cannot place is a named failed trial; the DMS error in the summary, JSON and text.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

#include "experiment_dms.hpp"
#include "experiment_report.hpp"
#include "experiment_stats.hpp"
#include "experiment_trial.hpp"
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
  static void SetUpTestSuite() {
    estimator_ = std::make_unique<DmsBallEstimator>(NAOKICK_CONFIG_DIR);
  }
  static void TearDownTestSuite() { estimator_.reset(); }
  static std::unique_ptr<DmsBallEstimator> estimator_;
};
std::unique_ptr<DmsBallEstimator> ExperimentDmsFrame::estimator_;

TEST(ExperimentDms, NaokickPlansForTheDmsBallAndFakelolaGetsTheTrueOne) {
  TrialSpec s = table2Spec();
  EXPECT_EQ(s.plannedBallM(), s.nominalBallM);  // without --dms: the nominal ball
  s.dmsBallM = Eigen::Vector2d(0.1512, -0.0519);
  const auto n = naokickCommand(s, "/tmp/x.sock");
  const auto f = fakelolaCommand(s, "/tmp/x.sock");
  EXPECT_TRUE(has(n, fmt::format("--kick-ball={},{}", 0.1512, -0.0519)));
  EXPECT_FALSE(has(n, "--kick-ball=0.15,-0.05"));
  EXPECT_TRUE(has(n, "--kick-target=2,0.6"));  // the target is given, not estimated
  EXPECT_TRUE(has(f, fmt::format("--ball={},{}", 0.15 + 0.001, -0.05 - 0.002)));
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
  const DmsEstimate e = estimator_->estimate(ball, dmsFrameSeed(1, 1));
  ASSERT_TRUE(e.ok()) << e.reason << ": " << e.message;
  EXPECT_EQ(e.network, "bottom_wide");
  EXPECT_FALSE(e.yuyv.empty());
  EXPECT_LT((e.ballM - ball).norm(), 0.01) << e.ballM.transpose();  // measured: 0.33 mm
  const DmsEstimate again = estimator_->estimate(ball, dmsFrameSeed(1, 1));
  EXPECT_EQ(again.ballM, e.ballM);  // the same seed, the same frame
}

TEST_F(ExperimentDmsFrame, ABallOutsideTheCameraViewIsANamedFailedTrial) {
  const DmsEstimate e = estimator_->estimate({-0.5, 0.0}, dmsFrameSeed(1, 1));  // behind
  EXPECT_EQ(e.reason, "dms-ball-not-found");
  EXPECT_EQ(e.message, "dms: ball not found in the rendered frame");
  const TrialRecord r = notRunTrial(table2Spec(), e.reason, e.message);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.naokickExit, -1);
  EXPECT_EQ(r.fakelolaExit, -1);
  EXPECT_EQ(summarize({r}, 19.36).failures.at("dms-ball-not-found"), 1);
}

TEST(ExperimentDms, AHeadPoseNoNetworkServesIsANamedFailure) {
  const DmsBallEstimator turned(NAOKICK_CONFIG_DIR, HeadPose{60.0 * kDeg, 25.0 * kDeg});
  const DmsEstimate e = turned.estimate({0.15, -0.05}, 1);
  EXPECT_EQ(e.reason, "dms-no-network");
  EXPECT_NE(e.message.find("yaw 60.0 deg"), std::string::npos) << e.message;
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

  e.dms = false;
  const nlohmann::json plain = experimentJson(e, summarize({}, 19.36), {}, true);
  EXPECT_FALSE(plain["dms"].get<bool>());
  EXPECT_TRUE(plain["dms_error_mean_mm"].is_null());
  EXPECT_EQ(experimentText(plain).find("dms:"), std::string::npos);
}

}  // namespace
}  // namespace naokick::tool

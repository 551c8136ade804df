// BallTrack: the kicked ball's rolling direction, speed and distance from synthetic paths
// sampled every 12 ms, and angleStats, the paper's success criterion over trials.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <random>
#include <vector>

#include "naokick/fakelola/ball_track.hpp"

namespace naokick::fakelola {
namespace {

constexpr double kFrameS = 0.012;
constexpr double kThetaDeg = 19.36;
const Eigen::Vector2d kRest{0.20, -0.05};  // in front of the kicking foot

Eigen::Vector2d unit(double deg) {
  const double r = deg * std::numbers::pi / 180.0;
  return {std::cos(r), std::sin(r)};
}

/// A roll in a straight line: at rest until startS, then (after an optional push in another
/// direction) launched at v0 and slowed by rolling friction (constant deceleration) to a stop.
struct Roll {
  double startS = 1.005;  // between two frames, as a real contact would be
  double v0 = 1.2;
  double decel = 0.3;  // rolls 2.4 m
  double deg = kThetaDeg;
  double pushS = 0.0;
  double pushMps = 0.0;
  double pushDeg = 0.0;

  double rolled(double tau) const {
    tau = std::clamp(tau, 0.0, v0 / decel);
    return v0 * tau - 0.5 * decel * tau * tau;
  }
  double speed(double t) const {
    const double tau = t - startS - pushS;
    return tau < 0.0 ? pushMps : std::max(0.0, v0 - decel * tau);
  }
  Eigen::Vector2d operator()(double t) const {
    const double tau = t - startS;
    if (tau <= 0.0) return kRest;
    return kRest + unit(pushDeg) * pushMps * std::min(tau, pushS) + unit(deg) * rolled(tau - pushS);
  }
};

/// The path sampled at 12 ms from t = 0 for durationS, with Gaussian noise on x and y.
BallTrack sampled(const std::function<Eigen::Vector2d(double)>& path, double durationS,
                  double noiseM = 0.0, unsigned seed = 1, BallTrackOptions options = {}) {
  BallTrack track(options);
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, noiseM > 0.0 ? noiseM : 1.0);
  const auto frames = static_cast<int>(std::round(durationS / kFrameS));
  for (int k = 0; k <= frames; ++k) {
    const double t = k * kFrameS;
    Eigen::Vector2d p = path(t);
    if (noiseM > 0.0) p += Eigen::Vector2d{noise(rng), noise(rng)};
    track.add(t, p);
  }
  return track;
}

/// An arc leaving kRest at θ whose heading turns by curvature κ (1/m) per metre rolled.
std::function<Eigen::Vector2d(double)> arc(double curvature) {
  return [curvature](double t) -> Eigen::Vector2d {
    const Roll roll;
    const double s = roll.rolled(t - roll.startS);
    if (curvature == 0.0) return kRest + unit(kThetaDeg) * s;
    const double h0 = kThetaDeg * std::numbers::pi / 180.0;
    const double h = h0 + curvature * s;
    return kRest +
           Eigen::Vector2d{std::sin(h) - std::sin(h0), std::cos(h0) - std::cos(h)} / curvature;
  };
}

double wrapTo180(double deg) { return std::remainder(deg, 360.0); }

TEST(BallTrack, NoSamplesIsNoKick) {
  const BallOutcome o = BallTrack().outcome();
  EXPECT_FALSE(o.kicked);
  EXPECT_EQ(o.fitMethod, "none");
  EXPECT_EQ(o.samples, 0U);
  const nlohmann::json j = toJson(o);
  EXPECT_TRUE(j["rest_xy_m"].is_null());
  EXPECT_TRUE(j["final_xy_m"].is_null());
}

TEST(BallTrack, BallAtRestIsNotKicked) {
  const BallOutcome o = sampled([](double) { return kRest; }, 3.0).outcome();
  EXPECT_FALSE(o.kicked);
  EXPECT_EQ(o.fitMethod, "none");
  EXPECT_EQ(o.fitPoints, 0);
  EXPECT_TRUE(std::isnan(o.directionDeg));
  EXPECT_TRUE(std::isnan(o.contactTimeS));
  EXPECT_EQ(o.speedMps, 0.0);
  EXPECT_EQ(o.distanceM, 0.0);
  EXPECT_EQ(o.pathLengthM, 0.0);
  EXPECT_FALSE(o.rolling);
  EXPECT_EQ(o.samples, 251U);
  EXPECT_TRUE(o.restXyM.isApprox(kRest));
  EXPECT_TRUE(o.finalXyM.isApprox(kRest));
}

TEST(BallTrack, NoisyBallAtRestIsNotKickedNorRollingAndHasNoPath) {
  // 0.5 mm of noise is 0.06 m/s frame to frame: the stop baseline and the path step hide it.
  const BallOutcome o = sampled([](double) { return kRest; }, 3.0, 0.0005, 7).outcome();
  EXPECT_FALSE(o.kicked);
  EXPECT_FALSE(o.rolling);
  EXPECT_LT(o.pathLengthM, 0.004);
  EXPECT_EQ(o.fitMethod, "none");
}

TEST(BallTrack, NudgeBelowThresholdIsNotKicked) {
  const BallOutcome o =
      sampled(
          [](double t) -> Eigen::Vector2d { return kRest + unit(30.0) * (t > 1.0 ? 0.003 : 0.0); },
          2.0)
          .outcome();
  EXPECT_FALSE(o.kicked);
  EXPECT_NEAR(o.distanceM, 0.003, 1e-12);
}

TEST(BallTrack, StraightRollGivesDirectionSpeedAndContact) {
  const Roll roll;
  const BallTrack track = sampled(roll, 2.5);
  const BallOutcome o = track.outcome();
  ASSERT_TRUE(o.kicked);
  EXPECT_EQ(o.fitMethod, "line");
  EXPECT_NEAR(o.directionDeg, kThetaDeg, 0.01);
  EXPECT_LT(o.fitRmsM, 1e-6);
  // Contact: the first frame after the ball left, within one frame of it.
  EXPECT_GE(o.contactTimeS, roll.startS);
  EXPECT_LE(o.contactTimeS, roll.startS + kFrameS);
  // The fit spans contact + 0.05 s to contact + 1.5 s (the ball is still rolling).
  EXPECT_NEAR(o.fitPoints, (1.5 - 0.05) / kFrameS, 1.0);
  // Speed: the mean velocity over 0.1 s after the skip, the speed at its middle, ~0.1 s after
  // contact; 1.2 m/s at contact is a · 0.1 s = 2.5 % more than that.
  EXPECT_NEAR(o.speedTimeS - o.contactTimeS, 0.1, kFrameS);
  EXPECT_NEAR(o.speedMps, roll.speed(o.speedTimeS), 0.02 * roll.speed(o.speedTimeS));
  EXPECT_NEAR(o.speedMps + roll.decel * (o.speedTimeS - roll.startS), roll.v0, 0.02 * roll.v0);
  EXPECT_NEAR(o.distanceM, roll.rolled(2.496 - roll.startS), 1e-9);
  EXPECT_NEAR(o.pathLengthM, o.distanceM, 1e-9);
  EXPECT_TRUE(o.rolling);  // 0.75 m/s at the last sample
  EXPECT_TRUE(o.restXyM.isApprox(kRest));
  EXPECT_EQ(track.dropped(), 0U);
}

TEST(BallTrack, SpeedIsTheLaunchSpeedWithoutFriction) {
  Roll roll;
  roll.decel = 1e-9;
  const BallOutcome o = sampled(roll, 2.5).outcome();
  EXPECT_NEAR(o.speedMps, 1.2, 1e-6);
}

TEST(BallTrack, DirectionAllRoundTheCircle) {
  // The principal axis has no sign: the roll's own displacement orients it.
  for (const double deg : {-179.5, -150.0, -90.0, -30.0, 0.0, 45.0, 90.0, 135.0, 180.0}) {
    SCOPED_TRACE(deg);
    Roll roll;
    roll.deg = deg;
    const BallOutcome o = sampled(roll, 2.5).outcome();
    ASSERT_EQ(o.fitMethod, "line");
    EXPECT_NEAR(wrapTo180(o.directionDeg - deg), 0.0, 0.01);
    EXPECT_GT(o.directionDeg, -180.0);
    EXPECT_LE(o.directionDeg, 180.0);
  }
}

TEST(BallTrack, ContactIsFoundWhenTheFirstSampleIsOff) {
  // Noise put the first sample 1.5 mm off: every still sample lies more than 1 mm from it.
  const Roll roll;
  const auto path = [&roll](double t) -> Eigen::Vector2d {
    return roll(t) + (t == 0.0 ? Eigen::Vector2d{0.0015, 0.0} : Eigen::Vector2d::Zero());
  };
  const BallOutcome o = sampled(path, 2.5).outcome();
  ASSERT_TRUE(o.kicked);
  EXPECT_GE(o.contactTimeS, roll.startS);
  EXPECT_LE(o.contactTimeS, roll.startS + kFrameS);
  EXPECT_NEAR(o.directionDeg, kThetaDeg, 0.01);
}

TEST(BallTrack, TheSkipLeavesThePushOutOfTheFit) {
  Roll roll;
  roll.pushS = 0.03;  // the foot shoves the ball 45° off for 30 ms
  roll.pushMps = 1.0;
  roll.pushDeg = kThetaDeg + 45.0;
  const BallOutcome o = sampled(roll, 2.5).outcome();
  ASSERT_EQ(o.fitMethod, "line");
  EXPECT_NEAR(o.directionDeg, kThetaDeg, 0.01);
  EXPECT_LT(o.fitRmsM, 1e-6);
  EXPECT_NEAR(o.speedMps, roll.speed(o.speedTimeS), 1e-6);

  // Without the skip the push points pull the line off.
  BallTrackOptions noSkip;
  noSkip.skipS = 0.0;
  const BallOutcome pushed = sampled(roll, 2.5, 0.0, 1, noSkip).outcome();
  ASSERT_EQ(pushed.fitMethod, "line");
  EXPECT_GT(std::abs(pushed.directionDeg - kThetaDeg), 0.04);  // 0.06° here
  EXPECT_GT(pushed.fitRmsM, 1e-3);                             // 1.9 mm here
}

TEST(BallTrack, HalfMillimetreNoiseKeepsDirectionWithinAFifthOfADegree) {
  const Roll roll;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    SCOPED_TRACE(seed);
    const BallOutcome o = sampled(roll, 2.5, 0.0005, seed).outcome();
    ASSERT_TRUE(o.kicked);
    EXPECT_EQ(o.fitMethod, "line");
    EXPECT_NEAR(o.directionDeg, kThetaDeg, 0.2);
    EXPECT_NEAR(o.fitRmsM, 0.0005, 0.0002);  // the noise itself, perpendicular to the line
    EXPECT_NEAR(o.speedMps, roll.speed(o.speedTimeS), 0.02 * roll.speed(o.speedTimeS));
    // 1 mm is 2 σ of the noise: the contact can come a frame or two early, never late.
    EXPECT_GE(o.contactTimeS, roll.startS - 2 * kFrameS);
    EXPECT_LE(o.contactTimeS, roll.startS + kFrameS);
    EXPECT_TRUE(o.rolling);
  }
}

TEST(BallTrack, CurvedPathShowsInTheResidual) {
  const BallOutcome straight = sampled(arc(0.0), 2.5).outcome();
  const BallOutcome bent = sampled(arc(0.05), 2.5).outcome();
  const BallOutcome curved = sampled(arc(0.5), 2.5).outcome();
  EXPECT_NEAR(straight.directionDeg, kThetaDeg, 0.01);
  EXPECT_LT(straight.fitRmsM, 1e-6);
  EXPECT_GT(bent.fitRmsM, 1e-3);
  EXPECT_GT(curved.fitRmsM, 8.0 * bent.fitRmsM);
  EXPECT_GT(curved.fitRmsM, 0.02);  // a 2 m radius over ~1.4 m: a 12 cm sagitta
  EXPECT_GT(curved.pathLengthM, curved.distanceM + 0.01);
  // It turns left: the fitted direction lies left of where it left.
  EXPECT_GT(curved.directionDeg, kThetaDeg + 5.0);
}

TEST(BallTrack, BallThatStopsEndsTheFitAndIsNotRolling) {
  Roll roll;
  roll.v0 = 0.6;
  roll.decel = 0.5;  // stops 1.2 s after contact, 0.36 m away
  const BallOutcome o = sampled(roll, 3.0).outcome();
  ASSERT_EQ(o.fitMethod, "line");
  EXPECT_NEAR(o.directionDeg, kThetaDeg, 0.01);
  EXPECT_FALSE(o.rolling);
  EXPECT_NEAR(o.distanceM, 0.36, 1e-9);
  EXPECT_NEAR(o.pathLengthM, 0.36, 1e-9);
  // Ends at the stop (within the stop baseline), not at contact + 1.5 s.
  EXPECT_LT(o.fitPoints, static_cast<int>((1.2 + 0.2 - 0.05) / kFrameS));
  EXPECT_GT(o.fitPoints, static_cast<int>((1.2 - 0.2 - 0.05) / kFrameS));
}

// A kick that reaches a 2 m target rolls for seconds: the distance is the whole roll, to where
// it stopped, not what the 1.5 s direction fit saw; the stop's time is reported.
TEST(BallTrack, ALongRollIsTrackedUntilItStops) {
  Roll roll;
  roll.v0 = 1.2;
  roll.decel = 0.3;  // stops 4 s after contact, 2.4 m away
  const BallOutcome o = sampled(roll, roll.startS + 6.0, 0.0005).outcome();
  ASSERT_EQ(o.fitMethod, "line");
  EXPECT_FALSE(o.rolling);
  EXPECT_NEAR(o.distanceM, 2.4, 0.003);
  ASSERT_TRUE(std::isfinite(o.stopTimeS));
  // Slower than 0.02 m/s over the 0.2 s baseline: within 0.2 s of the true stop.
  EXPECT_NEAR(o.stopTimeS, roll.startS + 4.0, 0.2);
  // Cut off while rolling: no stop, and the distance is what it had rolled.
  const BallOutcome cut = sampled(roll, roll.startS + 2.0).outcome();
  EXPECT_TRUE(cut.rolling);
  EXPECT_FALSE(std::isfinite(cut.stopTimeS));
  EXPECT_NEAR(cut.distanceM, roll.rolled(2.0), 0.02);
}

// One stop serves both: the fit's last point is the first stopped sample, and so is the stop
// time, unless the ball rolls again by the last sample (rolling: no stop time).
TEST(BallTrack, TheFitEndsAtTheStopSampleAndTheStopTimeIsThatSample) {
  Roll roll;
  roll.v0 = 0.6;
  roll.decel = 0.5;  // stops 1.2 s after contact: inside the 1.5 s window
  const auto frameOf = [](double t) { return static_cast<int>(std::round(t / kFrameS)); };
  const BallOutcome o = sampled(roll, 3.0).outcome();
  ASSERT_TRUE(std::isfinite(o.stopTimeS));
  EXPECT_NEAR(o.stopTimeS, roll.startS + 1.2, 0.2);
  // From 0.05 s after contact (5 frames at 12 ms) through the stopped sample.
  EXPECT_EQ(o.fitPoints, frameOf(o.stopTimeS) - (frameOf(o.contactTimeS) + 5) + 1);

  // Pushed again 0.5 s after it stopped: the fit still ends at the first stop.
  const auto pushedAgain = [&roll](double t) -> Eigen::Vector2d {
    const double againS = roll.startS + 1.7;
    return roll(t) + unit(kThetaDeg) * 0.3 * std::max(0.0, t - againS);
  };
  const BallOutcome again = sampled(pushedAgain, 3.0).outcome();
  EXPECT_TRUE(again.rolling);
  EXPECT_FALSE(std::isfinite(again.stopTimeS));
  EXPECT_EQ(again.fitPoints, o.fitPoints);

  // Stopped after the window: the fit is the whole window, the stop time later still.
  Roll longRoll;  // stops 4 s after contact
  const BallOutcome far = sampled(longRoll, longRoll.startS + 6.0).outcome();
  EXPECT_NEAR(far.fitPoints, (1.5 - 0.05) / kFrameS, 1.0);
  EXPECT_GT(far.stopTimeS, far.contactTimeS + 1.5);
}

TEST(BallTrack, ShortTrackFallsBackToEndpoints) {
  const Roll roll;
  const BallOutcome o = sampled(roll, roll.startS + 0.07).outcome();
  ASSERT_TRUE(o.kicked);
  EXPECT_EQ(o.fitMethod, "endpoints");
  EXPECT_LT(o.fitPoints, 3);
  EXPECT_NEAR(o.directionDeg, kThetaDeg, 1e-9);
  EXPECT_TRUE(o.rolling);
  EXPECT_GT(o.speedMps, 1.0);
}

TEST(BallTrack, DropsBeyondCapacityAndBadSamples) {
  BallTrackOptions options;
  options.maxSamples = 10;
  BallTrack track(options);
  track.add(0.0, kRest);
  track.add(0.0, kRest);  // not after the last
  track.add(0.012, {std::nan(""), 0.0});
  for (int k = 1; k <= 12; ++k) track.add(k * kFrameS, kRest);
  EXPECT_EQ(track.size(), 10U);
  EXPECT_EQ(track.dropped(), 5U);  // 2 bad + 3 beyond capacity
  EXPECT_EQ(track.outcome().dropped, 5U);
  track.reset();
  EXPECT_EQ(track.size(), 0U);
  EXPECT_EQ(track.dropped(), 0U);
}

TEST(BallTrack, JsonHasEveryKey) {
  const nlohmann::json j = toJson(sampled(Roll{}, 2.5).outcome());
  for (const char* key :
       {"kicked", "contact_time_s", "direction_deg", "speed_mps", "speed_time_s", "distance_m",
        "path_length_m", "fit_points", "fit_rms_m", "fit_method", "rolling", "stop_time_s",
        "rest_xy_m", "final_xy_m", "samples", "dropped"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["kicked"], true);
  EXPECT_EQ(j["fit_method"], "line");
  EXPECT_NEAR(j["direction_deg"].get<double>(), kThetaDeg, 0.01);
  ASSERT_EQ(j["rest_xy_m"].size(), 2U);
  EXPECT_DOUBLE_EQ(j["rest_xy_m"][0].get<double>(), kRest.x());
  EXPECT_DOUBLE_EQ(j["rest_xy_m"][1].get<double>(), kRest.y());

  const nlohmann::json rest = toJson(sampled([](double) { return kRest; }, 1.0).outcome());
  EXPECT_EQ(rest["kicked"], false);
  EXPECT_TRUE(rest["direction_deg"].is_null());
  EXPECT_TRUE(rest["contact_time_s"].is_null());
  EXPECT_EQ(rest["fit_method"], "none");
}

TEST(AngleStats, KnownNumbers) {
  const std::vector<double> d{19.0, 19.5, 20.0, 21.0};
  const AngleStats s = angleStats(d, kThetaDeg);
  EXPECT_EQ(s.n, 4);
  EXPECT_NEAR(s.meanDeg, 19.875, 1e-12);
  EXPECT_NEAR(s.stdDeg, std::sqrt(2.1875 / 3.0), 1e-12);  // 0.8539
  EXPECT_DOUBLE_EQ(s.successRate, 0.75);                  // 21° is 1.64° off
  EXPECT_DOUBLE_EQ(angleStats(d, kThetaDeg, 2.0).successRate, 1.0);
}

TEST(AngleStats, NoneAndOne) {
  const AngleStats none = angleStats({}, kThetaDeg);
  EXPECT_EQ(none.n, 0);
  EXPECT_TRUE(std::isnan(none.meanDeg));
  EXPECT_TRUE(std::isnan(none.stdDeg));
  EXPECT_TRUE(std::isnan(none.successRate));

  const std::vector<double> one{20.0};
  const AngleStats s = angleStats(one, kThetaDeg);
  EXPECT_EQ(s.n, 1);
  EXPECT_DOUBLE_EQ(s.meanDeg, 20.0);
  EXPECT_TRUE(std::isnan(s.stdDeg));  // n − 1 = 0
  EXPECT_DOUBLE_EQ(s.successRate, 1.0);
}

TEST(AngleStats, WrapsAroundTheBack) {
  const std::vector<double> d{179.0, -179.0};
  const AngleStats s = angleStats(d, 180.0);
  EXPECT_NEAR(s.meanDeg, 180.0, 1e-9);
  EXPECT_NEAR(s.stdDeg, std::sqrt(2.0), 1e-9);
  EXPECT_DOUBLE_EQ(s.successRate, 1.0);
}

TEST(AngleStats, UnkickedTrialIsAMiss) {
  const std::vector<double> d{19.0, std::nan(""), 20.0};
  const AngleStats s = angleStats(d, kThetaDeg);
  EXPECT_EQ(s.n, 3);
  EXPECT_NEAR(s.meanDeg, 19.5, 1e-12);
  EXPECT_NEAR(s.stdDeg, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(s.successRate, 2.0 / 3.0, 1e-12);
}

}  // namespace
}  // namespace naokick::fakelola

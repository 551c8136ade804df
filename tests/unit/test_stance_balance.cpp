// The single-support balance: inert without a live IMU or in double support, the correction's
// sign turns the body back toward the planned tilt, bounded by max_correction_rad.

#include <gtest/gtest.h>

#include "motion_fixture.hpp"
#include "naokick/motion/stance_balance.hpp"

namespace naokick::motion {
namespace {

using lola::Joint;

BalanceConfig gains() {
  BalanceConfig c;
  c.enabled = true;
  c.rollGain = 1.0;
  c.rollRateGainS = 0.05;
  c.pitchGain = 1.0;
  c.pitchRateGainS = 0.05;
  c.rollHipShare = 1.0;
  c.pitchHipShare = 0.0;
  c.maxCorrectionRad = 0.15;
  c.copDeadBandM = 0.005;
  c.copPitchGainRadPerM = 3.0;
  c.copRollGainRadPerM = 2.0;
  c.copMinLoadKg = 1.0;
  return c;
}

/// The stand: with the support sole flat, the torso is upright, so the planned tilt is ~0.
lola::SensorFrame imu(float roll, float pitch, float gyroX = 0.0F, float gyroY = 0.0F) {
  lola::SensorFrame s;
  s.angles = {roll, pitch};
  s.gyroscope = {gyroX, gyroY, 1e-4F};  // a live gyro is never exactly zero
  return s;
}

TEST(StanceBalance, InertUntilTheGyroHasEverMoved) {
  StanceBalance b(gains(), test::realRobot().model);
  JointAngles q = test::realConfig().stand.postureRad;
  lola::SensorFrame still;  // fakelola --echo: exactly zero
  still.angles = {0.1F, 0.0F};
  b.observe(still);
  EXPECT_FALSE(b.imuLive());
  EXPECT_EQ(b.apply(q, Support::Left, still), 0.0);
  EXPECT_EQ(q, test::realConfig().stand.postureRad);
}

TEST(StanceBalance, NothingInDoubleSupportOrWhenDisabled) {
  StanceBalance b(gains(), test::realRobot().model);
  JointAngles q = test::realConfig().stand.postureRad;
  const auto s = imu(0.1F, 0.1F);
  b.observe(s);
  EXPECT_EQ(b.apply(q, Support::Both, s), 0.0);
  BalanceConfig off = gains();
  off.enabled = false;
  StanceBalance d(off, test::realRobot().model);
  d.observe(s);
  EXPECT_EQ(d.apply(q, Support::Left, s), 0.0);
  EXPECT_EQ(q, test::realConfig().stand.postureRad);
}

TEST(StanceBalance, RollsTheSupportHipAndPitchesTheAnkleWithTheErrorsSign) {
  StanceBalance b(gains(), test::realRobot().model);
  const JointAngles stand = test::realConfig().stand.postureRad;
  JointAngles q = stand;
  const auto s = imu(0.05F, -0.02F);  // tilted toward −y (right) and leaning back
  b.observe(s);
  b.apply(q, Support::Left, s);
  // A positive hip roll turns the body above it toward +y: back against the error.
  EXPECT_NEAR(q[Joint::LHipRoll] - stand[Joint::LHipRoll], 0.05, 0.01);
  EXPECT_NEAR(q[Joint::LAnkleRoll] - stand[Joint::LAnkleRoll], 0.0, 1e-12);  // roll: hip only
  EXPECT_NEAR(q[Joint::LAnklePitch] - stand[Joint::LAnklePitch], -0.02, 0.01);
  EXPECT_EQ(q[Joint::RHipRoll], stand[Joint::RHipRoll]) << "the swing leg is left alone";
  // The other side supports: its joints move instead.
  JointAngles r = stand;
  b.apply(r, Support::Right, s);
  EXPECT_GT(r[Joint::RHipRoll], stand[Joint::RHipRoll]);
  EXPECT_EQ(r[Joint::LHipRoll], stand[Joint::LHipRoll]);
}

TEST(StanceBalance, GyroDampsAndTheCorrectionIsBounded) {
  StanceBalance b(gains(), test::realRobot().model);
  const JointAngles stand = test::realConfig().stand.postureRad;
  JointAngles q = stand;
  const auto s = imu(0.0F, 0.0F, 1.0F, 0.0F);  // turning at 1 rad/s about x
  b.observe(s);
  b.apply(q, Support::Left, s);
  EXPECT_NEAR(q[Joint::LHipRoll] - stand[Joint::LHipRoll], 0.05, 0.01);
  JointAngles big = stand;
  const auto t = imu(1.0F, -1.0F);
  EXPECT_NEAR(b.apply(big, Support::Left, t), 0.15, 1e-9);
  EXPECT_NEAR(big[Joint::LHipRoll] - stand[Joint::LHipRoll], 0.15, 1e-9);
  EXPECT_NEAR(big[Joint::LAnklePitch] - stand[Joint::LAnklePitch], -0.15, 1e-9);
  EXPECT_NEAR(b.maxCorrectionRad(), 0.15, 1e-9);
}

TEST(StanceBalance, BothFeetDownLetTheCorrectionGoByTheShareAFrameALiftedLegAtOnce) {
  BalanceConfig c = gains();
  c.releasePerFrame = 0.25;
  StanceBalance b(c, test::realRobot().model);
  const JointAngles stand = test::realConfig().stand.postureRad;
  const auto tilted = imu(0.05F, 0.0F);
  b.observe(tilted);
  JointAngles q = stand;
  b.apply(q, Support::Left, tilted);
  const double held = q[Joint::LHipRoll] - stand[Joint::LHipRoll];
  ASSERT_GT(std::abs(held), 0.02);
  // Both feet down: the left leg's correction goes by a quarter a frame, whatever the IMU says
  // now. Then the right foot alone: the left, in the air, has none; the right its own.
  double expected = held;
  for (int k = 0; k < 2; ++k) {
    q = stand;
    b.apply(q, Support::Both, tilted);
    expected *= 0.75;
    EXPECT_NEAR(q[Joint::LHipRoll] - stand[Joint::LHipRoll], expected, 1e-9);
  }
  q = stand;
  b.apply(q, Support::Right, tilted);
  EXPECT_EQ(q[Joint::LHipRoll], stand[Joint::LHipRoll]);
  EXPECT_GT(std::abs(q[Joint::RHipRoll] - stand[Joint::RHipRoll]), 0.02);
}

/// The stand's IMU with the support foot's FSRs (kg, FL FR RL RR) loaded so.
lola::SensorFrame loaded(Support support, std::array<float, 4> kg) {
  lola::SensorFrame s = imu(0.0F, 0.0F);
  const std::size_t base = support == Support::Left ? 0 : 4;
  for (std::size_t i = 0; i < 4; ++i) s.fsr[base + i] = kg[i];
  return s;
}

/// The plan's ZMP the tests compare with: the evenly loaded foot's CoP.
const Eigen::Vector2d kEvenCopM((0.07025 * 2 - 0.03025 - 0.02965) / 4.0,
                                (0.0299 * 2 - 0.0231 - 0.0191) / 4.0);

/// The support leg's corrections for a CoP so loaded against a plan's ZMP, less those without
/// a ZMP (the IMU's share of the stand is not quite zero).
JointAngles copCorrection(Support support, std::array<float, 4> kg,
                          std::optional<Eigen::Vector2d> zmp = Eigen::Vector2d(0.02, 0.0)) {
  StanceBalance b(gains(), test::realRobot().model);
  JointAngles none = test::realConfig().stand.postureRad;
  JointAngles q = none;
  const auto s = loaded(support, kg);
  b.observe(s);
  b.apply(none, support, s);
  b.apply(q, support, s, zmp);
  JointAngles d{};
  for (std::size_t i = 0; i < lola::kJointCount; ++i) d[i] = q[i] - none[i];
  return d;
}

TEST(StanceBalance, ACentreOfPressureAheadOfThePlansGivesTheAnkleWay) {
  // All on the front sensors (x 70.25 mm) against a ZMP at 20 mm: 50.25 mm apart, 45.25 mm
  // past the 5 mm band, 3 rad/m: the ankle gives 0.136 rad toes-up (negative AnklePitch).
  const JointAngles d = copCorrection(Support::Left, {3.0F, 3.0F, 0.0F, 0.0F});
  EXPECT_NEAR(d[Joint::LAnklePitch], -3.0 * 0.04525, 1e-6);
  EXPECT_NEAR(d[Joint::LHipRoll], 0.0, 0.01);
  // At the heel the other way.
  EXPECT_GT(copCorrection(Support::Left, {0.0F, 0.0F, 3.0F, 3.0F})[Joint::LAnklePitch], 0.05);
  // Within the band of the plan's ZMP: nothing.
  const JointAngles inside =
      copCorrection(Support::Left, {1.0F, 1.0F, 1.0F, 1.0F}, Eigen::Vector2d(kEvenCopM));
  EXPECT_NEAR(inside[Joint::LAnklePitch], 0.0, 1e-9);
}

TEST(StanceBalance, APlannedZmpBeyondTheSensorsIsComparedOnTheirEdge) {
  // A ZMP at the toes (x 0.10) reads as the front sensors' line: a foot loaded there agrees.
  const JointAngles d =
      copCorrection(Support::Left, {3.0F, 3.0F, 0.0F, 0.0F}, Eigen::Vector2d(0.10, 0.0034));
  EXPECT_NEAR(d[Joint::LAnklePitch], 0.0, 1e-9);
}

TEST(StanceBalance, ACentreOfPressureOutsideThePlansRollsTheAnkleAndHipTowardIt) {
  // Left foot, its outer (+y) sensors, the plan's ZMP at y 0: the error is +y, the roll
  // correction positive (2 rad/m), at the hip (roll_hip_share 1).
  const JointAngles left =
      copCorrection(Support::Left, {3.0F, 0.0F, 3.0F, 0.0F}, Eigen::Vector2d(kEvenCopM.x(), 0.0));
  EXPECT_NEAR(left[Joint::LHipRoll], 2.0 * (0.0299 - 0.005), 1e-6);
  // Right foot, its outer (−y) sensors FR and RR: the mirror.
  const JointAngles right =
      copCorrection(Support::Right, {0.0F, 3.0F, 0.0F, 3.0F}, Eigen::Vector2d(kEvenCopM.x(), 0.0));
  EXPECT_NEAR(right[Joint::RHipRoll], -2.0 * (0.0299 - 0.005), 1e-6);
  EXPECT_EQ(right[Joint::LHipRoll], 0.0) << "the swing leg is left alone";
}

TEST(StanceBalance, UnloadedOrDeadFsrsOrNoPlannedZmpCorrectNothing) {
  // Below cop_min_load_kg (the foot barely touching, or FSRs that read zero): no CoP.
  EXPECT_NEAR(copCorrection(Support::Left, {0.4F, 0.4F, 0.0F, 0.0F})[Joint::LAnklePitch], 0.0,
              1e-9);
  EXPECT_NEAR(copCorrection(Support::Right, {0.0F, 0.0F, 0.0F, 0.0F})[Joint::RAnklePitch], 0.0,
              1e-9);
  // A plan without a ZMP (the stand, the sit-down).
  EXPECT_NEAR(
      copCorrection(Support::Left, {3.0F, 3.0F, 0.0F, 0.0F}, std::nullopt)[Joint::LAnklePitch], 0.0,
      1e-9);
}

TEST(StanceBalance, NoCentreOfPressureWhileTheSwingFootStillBearsWeight) {
  // The plan is in single support but the swing foot has not left the ground yet (the servos
  // lag the plan): the support foot's CoP is not the body's, so it corrects nothing.
  StanceBalance b(gains(), test::realRobot().model);
  lola::SensorFrame s = loaded(Support::Left, {3.0F, 3.0F, 0.0F, 0.0F});
  s.fsr[4] = s.fsr[5] = 0.6F;  // 1.2 kg still on the right foot
  b.observe(s);
  JointAngles none = test::realConfig().stand.postureRad;
  JointAngles q = none;
  b.apply(none, Support::Left, s);
  b.apply(q, Support::Left, s, Eigen::Vector2d(0.02, 0.0));
  EXPECT_EQ(q, none);
  EXPECT_EQ(b.maxCopErrorM(), 0.0);
}

}  // namespace
}  // namespace naokick::motion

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

}  // namespace
}  // namespace naokick::motion

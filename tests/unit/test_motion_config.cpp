#include <gtest/gtest.h>

#include <filesystem>
#include <initializer_list>
#include <string>
#include <utility>

#include "motion_fixture.hpp"
#include "naokick/config/config_error.hpp"
#include "naokick/model/center_of_mass.hpp"
#include "naokick/model/stand_posture.hpp"
#include "temp_config_dir.hpp"

namespace naokick::motion {
namespace {

namespace fs = std::filesystem;

/// A copy of the real config folder in which one file can be broken.
class BrokenConfig : public ::testing::Test {
 protected:
  std::string error() {
    try {
      const model::Robot robot = model::loadRobot(dir.path());
      (void)loadMotionConfig(robot, dir.path());
    } catch (const config::ConfigError& e) {
      return e.what();
    }
    return "no error";
  }
  test::TempConfigDir dir;
};

TEST(MotionConfig, TheShippedConfigLoadsAndTheStandLegsComeFromTheIK) {
  const MotionConfig& c = test::realConfig();
  const model::Robot& robot = test::realRobot();
  EXPECT_DOUBLE_EQ(robot.limits[lola::Joint::RAnkleRoll].maxRad, 0.3979);
  EXPECT_DOUBLE_EQ(c.stand.stiffness[lola::Joint::RHipPitch], 0.8);
  EXPECT_DOUBLE_EQ(c.stand.postureRad[lola::Joint::LShoulderPitch], 1.50);  // nao_v6.yaml
  // The legs: bent knees (hips at 0.22 m), mirror-symmetric, soles flat.
  EXPECT_GT(c.stand.postureRad[lola::Joint::LKneePitch], 0.5);
  EXPECT_NEAR(c.stand.postureRad[lola::Joint::LKneePitch],
              c.stand.postureRad[lola::Joint::RKneePitch], 1e-9);
  EXPECT_NEAR(c.stand.postureRad[lola::Joint::LHipRoll], -c.stand.postureRad[lola::Joint::RHipRoll],
              1e-9);
  // With these arms, the whole-body CoM stands over the centre of the feet (issue 3: ≤ 5 mm).
  const Eigen::Vector3d com = model::comInRobotFrame(robot.model, c.stand.postureRad);
  const Eigen::Vector2d feetCentre(robot.model.sole.centreInSoleM(model::Side::Left).x(), 0.0);
  EXPECT_LT((com.head<2>() - feetCentre).norm(), 0.005) << com.transpose();
  const auto expected = model::standPosture(robot.model, robot.limits, c.stand.postureRad);
  for (std::size_t i = 0; i < lola::kJointCount; ++i) {
    EXPECT_NEAR(c.stand.postureRad[i], expected[i], 1e-12) << lola::kJointNames[i];
  }
}

TEST(MotionConfig, TheMotorsAreTheRobotsAndEachJointHasItsClass) {
  const model::Motors& m = test::realRobot().model.motors;
  EXPECT_DOUBLE_EQ(m.of(lola::Joint::RHipPitch).stallTorqueNm, 7.79);  // leg type B
  EXPECT_DOUBLE_EQ(m.of(lola::Joint::LAnklePitch).stallTorqueNm, 7.79);
  EXPECT_DOUBLE_EQ(m.of(lola::Joint::RHipRoll).stallTorqueNm, 11.98);  // leg type A
  EXPECT_DOUBLE_EQ(m.of(lola::Joint::LHipYawPitch).stallTorqueNm, 11.98);
  EXPECT_DOUBLE_EQ(m.of(lola::Joint::HeadPitch).stallTorqueNm, 2.61);
  EXPECT_DOUBLE_EQ(m.of(lola::Joint::RHand).stallTorqueNm, 0.40);
  EXPECT_DOUBLE_EQ(m.of(lola::Joint::RKneePitch).reflectedInertiaKgM2, 0.0017);
}

TEST_F(BrokenConfig, AMissingOrImpossibleMotorFigureIsNamed) {
  dir.replace("nao_v6.yaml", "leg_b:  {stall_torque_nm: 7.79,", "leg_b:  {stall_torque: 7.79,");
  EXPECT_NE(error().find("motors.leg_b.stall_torque_nm"), std::string::npos) << error();
  dir.restore("nao_v6.yaml");
  dir.replace("nao_v6.yaml", "reflected_inertia_kgm2: 0.0041", "reflected_inertia_kgm2: -0.0041");
  EXPECT_NE(error().find("motors.leg_a.reflected_inertia_kgm2"), std::string::npos) << error();
}

TEST_F(BrokenConfig, AServoLeadOutOfRangeIsNamed) {
  EXPECT_DOUBLE_EQ(test::realConfig().servoLeadS, 0.024);
  dir.replace("motion.yaml", "  lead_s: 0.024", "  lead_s: 0.5");
  EXPECT_NE(error().find("servo_lead.lead_s"), std::string::npos) << error();
  dir.restore("motion.yaml");
  dir.replace("motion.yaml", "  lead_s: 0.024", "  lead: 0.024");
  EXPECT_NE(error().find("servo_lead.lead_s"), std::string::npos) << error();
}

TEST_F(BrokenConfig, MissingJointIsNamed) {
  dir.replace("joints.yaml", "  RKneePitch:", "  RKneePitchX:");
  EXPECT_NE(error().find("unknown joint 'RKneePitchX'"), std::string::npos) << error();
}

TEST_F(BrokenConfig, PostureOutsideTheLimitsIsNamed) {
  dir.replace("nao_v6.yaml", "LShoulderRoll: 0.15", "LShoulderRoll: 2.5");
  const std::string e = error();
  EXPECT_NE(e.find("stand.upper_body_rad"), std::string::npos) << e;
  EXPECT_NE(e.find("LShoulderRoll = 2.5"), std::string::npos) << e;
}

TEST_F(BrokenConfig, LegJointsInTheStandAreRefusedAndAnUnreachableStandIsNamed) {
  dir.replace(
      "nao_v6.yaml", "    HeadYaw: 0.0\n    HeadPitch: 0.0\n    LShoulderPitch: 1.50",
      "    HeadYaw: 0.0\n    HeadPitch: 0.0\n    LKneePitch: 1.0\n    LShoulderPitch: 1.50");
  EXPECT_NE(error().find("LKneePitch is a leg joint"), std::string::npos) << error();
  dir.restore("nao_v6.yaml");
  dir.replace("nao_v6.yaml", "hip_height_m: 0.220", "hip_height_m: 0.300");
  EXPECT_NE(error().find("stand.hip_height_m: 0.3 is outside"), std::string::npos) << error();
}

TEST_F(BrokenConfig, InvertedLimitsNotANumberAndMissingFile) {
  dir.replace("joints.yaml", "HeadPitch:      {min_rad: -0.6720, max_rad: 0.5149",
              "HeadPitch:      {min_rad: 0.6720, max_rad: 0.5149");
  EXPECT_NE(error().find("joints.HeadPitch: min_rad 0.672 is not below max_rad 0.5149"),
            std::string::npos)
      << error();
  dir.restore("joints.yaml");
  dir.replace("motion.yaml", "duration_s: 3.0          #", "duration_s: soon #");
  EXPECT_NE(error().find("stand.duration_s: 'soon' is not a number"), std::string::npos) << error();
  fs::remove(dir.file("motion.yaml"));
  EXPECT_NE(error().find("motion.yaml: config file not found"), std::string::npos) << error();
}

TEST_F(BrokenConfig, KeysLeftWhereTheyWereBeforeTheyMovedAreNamed) {
  dir.replace("motion.yaml", "stand:\n", "stand:\n  upper_body_rad: {HeadYaw: 0.0}\n");
  EXPECT_NE(error().find("motion.yaml: stand.upper_body_rad: has moved to nao_v6.yaml: "
                         "stand.upper_body_rad"),
            std::string::npos)
      << error();
  dir.restore("motion.yaml");
  dir.write("motion.yaml", dir.read("motion.yaml") + "realtime:\n  motion_priority: 40\n");
  EXPECT_NE(error().find("motion.yaml: realtime: has moved to realtime.yaml"), std::string::npos)
      << error();
}

TEST_F(BrokenConfig, FractionalCountsAndJointKeysThatAreNotNamesAreRefused) {
  dir.replace("motion.yaml", "lost_frames_limp: 25", "lost_frames_limp: 1.5");
  EXPECT_NE(error().find("motion.yaml: safety.lost_frames_limp: 1.5 is not a whole number"),
            std::string::npos)
      << error();
  dir.restore("motion.yaml");
  dir.replace("joints.yaml", "  HeadYaw:", "  [HeadYaw]:");
  EXPECT_NE(error().find("joints.yaml: joints: line 5: a key that is not a name"),
            std::string::npos)
      << error();
}

// The sections read as tables of numbers (safety, balance, plausibility, deadline): each key
// lands in its own member, and a bad one is named by file and key. Every value is made distinct
// from the others, so that two rows with their members swapped would show.
TEST_F(BrokenConfig, EachTabledNumberLandsInItsOwnMember) {
  for (const auto& [from, to] : std::initializer_list<std::pair<const char*, const char*>>{
           {"speed_fraction: 0.9", "speed_fraction: 0.85"},
           {"stiffness_rate_per_s: 2.0", "stiffness_rate_per_s: 2.1"},
           {"roll_gain: 0.7", "roll_gain: 0.71"},
           {"roll_rate_gain_s: 0.02", "roll_rate_gain_s: 0.021"},
           {"pitch_gain: 0.7", "pitch_gain: 0.72"},
           {"pitch_rate_gain_s: 0.02", "pitch_rate_gain_s: 0.022"},
           {"roll_hip_share: 1.0", "roll_hip_share: 0.9"},
           {"pitch_hip_share: 0.0", "pitch_hip_share: 0.1"},
           {"max_correction_rad: 0.15", "max_correction_rad: 0.16"},
           {"cop_dead_band_m: 0.010", "cop_dead_band_m: 0.011"},
           {"cop_pitch_gain_rad_per_m: 0.0", "cop_pitch_gain_rad_per_m: 0.5"},
           {"cop_roll_gain_rad_per_m: 0.0", "cop_roll_gain_rad_per_m: 0.6"},
           {"cop_min_load_kg: 1.0", "cop_min_load_kg: 1.2"},
           {"joint_range_margin_rad: 0.15", "joint_range_margin_rad: 0.11"},
           {"joint_speed_margin: 4.0", "joint_speed_margin: 4.2"},
           {"max_acceleration_m_s2: 160.0", "max_acceleration_m_s2: 161.0"},
           {"max_gyro_rad_s: 35.0", "max_gyro_rad_s: 36.0"},
           {"fsr_mass_margin: 4.0", "fsr_mass_margin: 4.3"},
           {"min_temperature_c: -20.0", "min_temperature_c: -21.0"},
           {"max_temperature_c: 150.0", "max_temperature_c: 151.0"},
           {"margin_s: 1.0", "margin_s: 1.1"},
           {"max_path_s: 10.0", "max_path_s: 11.0"}}) {
    dir.replace("motion.yaml", from, to);
  }
  const MotionConfig c = loadMotionConfig(test::realRobot(), dir.path());
  EXPECT_DOUBLE_EQ(c.safety.speedFraction, 0.85);
  EXPECT_DOUBLE_EQ(c.safety.stiffnessRatePerS, 2.1);
  EXPECT_DOUBLE_EQ(c.balance.rollGain, 0.71);
  EXPECT_DOUBLE_EQ(c.balance.rollRateGainS, 0.021);
  EXPECT_DOUBLE_EQ(c.balance.pitchGain, 0.72);
  EXPECT_DOUBLE_EQ(c.balance.pitchRateGainS, 0.022);
  EXPECT_DOUBLE_EQ(c.balance.rollHipShare, 0.9);
  EXPECT_DOUBLE_EQ(c.balance.pitchHipShare, 0.1);
  EXPECT_DOUBLE_EQ(c.balance.maxCorrectionRad, 0.16);
  EXPECT_DOUBLE_EQ(c.balance.copDeadBandM, 0.011);
  EXPECT_DOUBLE_EQ(c.balance.copPitchGainRadPerM, 0.5);
  EXPECT_DOUBLE_EQ(c.balance.copRollGainRadPerM, 0.6);
  EXPECT_DOUBLE_EQ(c.balance.copMinLoadKg, 1.2);
  EXPECT_DOUBLE_EQ(c.plausibility.jointRangeMarginRad, 0.11);
  EXPECT_DOUBLE_EQ(c.plausibility.jointSpeedMargin, 4.2);
  EXPECT_DOUBLE_EQ(c.plausibility.maxAccelerationMPerS2, 161.0);
  EXPECT_DOUBLE_EQ(c.plausibility.maxGyroRadPerS, 36.0);
  EXPECT_DOUBLE_EQ(c.plausibility.fsrMassMargin, 4.3);
  EXPECT_DOUBLE_EQ(c.plausibility.minTemperatureC, -21.0);
  EXPECT_DOUBLE_EQ(c.plausibility.maxTemperatureC, 151.0);
  EXPECT_DOUBLE_EQ(c.deadline.marginS, 1.1);
  EXPECT_DOUBLE_EQ(c.deadline.maxPathS, 11.0);
}

TEST_F(BrokenConfig, ATabledNumberOutOfRangeOrMissingIsNamed) {
  dir.replace("motion.yaml", "max_gyro_rad_s: 35.0", "max_gyro_rad_s: 2000");
  EXPECT_NE(error().find("motion.yaml: plausibility.max_gyro_rad_s: 2000 is outside [1, 1000]"),
            std::string::npos)
      << error();
  dir.restore("motion.yaml");
  dir.replace("motion.yaml", "roll_hip_share: 1.0", "roll_hip_share: 1.5");
  EXPECT_NE(error().find("motion.yaml: balance.roll_hip_share: 1.5 is outside [0, 1]"),
            std::string::npos)
      << error();
  dir.restore("motion.yaml");
  dir.replace("motion.yaml", "max_path_s: 10.0", "max_path: 10.0");
  EXPECT_NE(error().find("motion.yaml: deadline.max_path_s: missing"), std::string::npos)
      << error();
}

TEST_F(BrokenConfig, TooFastStiffnessRampIsRefused) {
  dir.replace("motion.yaml", "stiffness_ramp_s: 1.0", "stiffness_ramp_s: 0.1");
  EXPECT_NE(error().find("faster than safety.stiffness_rate_per_s"), std::string::npos) << error();
}

TEST_F(BrokenConfig, SagSectionIsReadAndChecked) {
  const MotionConfig ok = loadMotionConfig(test::realRobot(), dir.path());
  EXPECT_TRUE(ok.sag.enabled);
  EXPECT_EQ(ok.sag.latencyFrames, 3);
  EXPECT_TRUE(ok.sag.joints[0]);   // HipRoll
  EXPECT_FALSE(ok.sag.joints[2]);  // KneePitch

  // Fed back 3 frames late, an integral at 0.45 a frame oscillates (the bound is 0.445).
  dir.replace("motion.yaml", "gain_per_frame: 0.15", "gain_per_frame: 0.45");
  EXPECT_NE(error().find("sag.gain_per_frame: 0.45 oscillates with latency_frames = 3: keep it "
                         "below 0.445"),
            std::string::npos)
      << error();
  dir.restore("motion.yaml");
  dir.replace("motion.yaml", "latency_frames: 3", "latency_frames: 2.5");
  EXPECT_NE(error().find("sag.latency_frames"), std::string::npos) << error();
  EXPECT_NE(error().find("whole number"), std::string::npos) << error();
  dir.restore("motion.yaml");
  dir.replace("motion.yaml", "joints: [HipRoll]", "joints: [HipYawPitch]");
  EXPECT_NE(error().find("'HipYawPitch' is not one of"), std::string::npos) << error();
  dir.restore("motion.yaml");
  dir.replace("motion.yaml", "joints: [HipRoll]", "joints: [[HipRoll]]");
  EXPECT_NE(error().find("sag.joints: has an entry that is not a joint name"), std::string::npos)
      << error();
}

}  // namespace
}  // namespace naokick::motion

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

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

// motion.yaml's safety sections (plausibility, deadline, robot_limits, fall): the shipped values
// load, and a bad one is named with its file and key.

#include <gtest/gtest.h>

#include <string>

#include "motion_fixture.hpp"
#include "naokick/config/config_error.hpp"
#include "temp_config_dir.hpp"

namespace naokick::motion {
namespace {

std::string loadError(const test::TempConfigDir& dir) {
  try {
    const model::Robot robot = model::loadRobot(dir.path());
    (void)loadMotionConfig(robot, dir.path());
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SafetyConfig, TheShippedThresholdsLoad) {
  const MotionConfig& c = test::realConfig();
  EXPECT_DOUBLE_EQ(c.robotLimits.temperatureWarnC, 68.0);
  EXPECT_DOUBLE_EQ(c.robotLimits.temperatureCriticalC, 74.0);
  EXPECT_EQ(c.robotLimits.statusCritical, 2);
  EXPECT_DOUBLE_EQ(c.robotLimits.batteryCritical, 0.10);
  EXPECT_DOUBLE_EQ(c.fall.tiltRad, 0.785);
  EXPECT_DOUBLE_EQ(c.deadline.maxPathS, 10.0);
  EXPECT_DOUBLE_EQ(c.plausibility.jointSpeedMargin, 4.0);
}

TEST(SafetyConfig, ABadValueIsNamedWithItsKey) {
  test::TempConfigDir dir;
  dir.replace("motion.yaml", "temperature_critical_c: 74.0", "temperature_critical_c: 60.0");
  EXPECT_NE(loadError(dir).find("robot_limits.temperature_critical_c"), std::string::npos)
      << loadError(dir);
  dir.restore("motion.yaml");
  dir.replace("motion.yaml", "status_warn: 1", "status_warn: 1.5");
  EXPECT_NE(loadError(dir).find("robot_limits.status_warn: must be a whole number"),
            std::string::npos)
      << loadError(dir);
  dir.restore("motion.yaml");
  dir.replace("motion.yaml", "shoulder_roll_rad: 0.1", "shoulder_roll_rad: 1.5");
  EXPECT_NE(loadError(dir).find("fall.shoulder_roll_rad: 1.5 is outside"), std::string::npos)
      << loadError(dir);
  dir.restore("motion.yaml");
  dir.replace("motion.yaml", "head_pitch_falling_backward_rad: 0.45",
              "head_pitch_falling_backward_rad: 0.9");
  EXPECT_NE(loadError(dir).find("fall.head_pitch_falling_backward_rad"), std::string::npos)
      << loadError(dir);
  // A count of frames is whole: 2.5 is refused by name, not cut to 2.
  dir.restore("motion.yaml");
  dir.replace("motion.yaml", "confirm_frames: 3", "confirm_frames: 2.5");
  EXPECT_NE(loadError(dir).find("fall.confirm_frames: 2.5 is not a whole number"),
            std::string::npos)
      << loadError(dir);
}

}  // namespace
}  // namespace naokick::motion

// config/realtime.yaml: the motion thread's real-time set-up, read and checked with errors that
// name the file and the key.

#include <gtest/gtest.h>

#include <string>

#include "naokick/app/realtime_config.hpp"
#include "naokick/config/config_dir.hpp"
#include "temp_config_dir.hpp"

namespace naokick::app {
namespace {

class BrokenRealtime : public ::testing::Test {
 protected:
  std::string error() {
    try {
      (void)readRealtimeConfig(config::ConfigDir(dir.path()).load("realtime.yaml"));
    } catch (const config::ConfigError& e) {
      return e.what();
    }
    return "no error";
  }
  test::TempConfigDir dir;
};

TEST_F(BrokenRealtime, TheShippedSectionIsReadAndABrokenOneNamed) {
  const RealtimeConfig ok = readRealtimeConfig(config::ConfigDir(dir.path()).load("realtime.yaml"));
  EXPECT_EQ(ok.motionPriority, 40);
  EXPECT_EQ(ok.visionPriority, 20);
  EXPECT_EQ(ok.motionCpu, -1);
  EXPECT_TRUE(ok.lockMemory);
  EXPECT_EQ(ok.prefaultStackKib, 256);
  EXPECT_EQ(ok.overrunBudgetUs, 1000);

  dir.replace("realtime.yaml", "vision_priority: 20", "vision_priority: 40");
  EXPECT_NE(error().find("realtime.yaml: realtime.vision_priority: 40 must be below "
                         "motion_priority 40"),
            std::string::npos)
      << error();
  dir.restore("realtime.yaml");
  dir.replace("realtime.yaml", "lock_memory: true", "lock_memory: maybe");
  EXPECT_NE(error().find("realtime.lock_memory: 'maybe' is not true or false"), std::string::npos)
      << error();
  dir.restore("realtime.yaml");
  dir.replace("realtime.yaml", "motion_priority: 40", "motion_priority: 120");
  EXPECT_NE(error().find("realtime.motion_priority: 120 is outside [0, 99]"), std::string::npos)
      << error();
}

TEST(RealtimeConfig, NoRealtimeTurnsEveryStepOff) {
  RealtimeConfig c;
  turnOffRealtime(c);
  EXPECT_EQ(c.motionPriority, 0);
  EXPECT_EQ(c.visionPriority, 0);
  EXPECT_EQ(c.motionCpu, -1);
  EXPECT_FALSE(c.lockMemory);
  EXPECT_EQ(c.prefaultStackKib, 0);
}

}  // namespace
}  // namespace naokick::app

#pragma once
// The project's real config, loaded as the module loads it: the robot's body and the tick's
// settings over it.

#include "naokick/lola/frames.hpp"
#include "naokick/model/robot.hpp"
#include "naokick/motion/motion_config.hpp"

namespace naokick::test {

inline const model::Robot& realRobot() {
  static const model::Robot robot = model::loadRobot(NAOKICK_CONFIG_DIR);
  return robot;
}

inline const motion::MotionConfig& realConfig() {
  static const motion::MotionConfig cfg = motion::loadMotionConfig(realRobot(), NAOKICK_CONFIG_DIR);
  return cfg;
}

/// A sensor frame of a robot sitting where the sit posture is, limp, cool and charged.
inline lola::SensorFrame sittingFrame() {
  lola::SensorFrame f;
  const auto& cfg = realConfig();
  for (std::size_t i = 0; i < lola::kJointCount; ++i) {
    f.position[i] = static_cast<float>(cfg.sit.postureRad[i]);
  }
  f.accelerometer = {0.0F, 0.0F, -9.81F};
  f.temperature.fill(35.0F);
  f.battery.charge = 0.99F;
  return f;
}

}  // namespace naokick::test

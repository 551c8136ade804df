#pragma once
// The shipped robot, motion config and walk.yaml, loaded once for the walk's unit tests.

#include <filesystem>

#include "naokick/motion/motion_config.hpp"
#include "naokick/walk/walk_plan.hpp"

namespace naokick::walk::test {

struct Fixture {
  model::Robot robot = model::loadRobot(NAOKICK_CONFIG_DIR);
  motion::MotionConfig motion = motion::loadMotionConfig(robot, NAOKICK_CONFIG_DIR);
  WalkConfig walk = loadWalkConfig(std::filesystem::path(NAOKICK_CONFIG_DIR) / "walk.yaml");
  WalkBody body() const { return {robot, motion.stand.postureRad, motion.safety.speedFraction}; }
};

inline const Fixture& fixture() {
  static const Fixture f;
  return f;
}

}  // namespace naokick::walk::test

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

/// How far every corner of the swing sole at `swing` lies past the support sole's inner edge,
/// seen from the support sole (negative: they overlap).
inline double soleGapM(const walk::GroundPose& support, const walk::GroundPose& swing,
                       model::Side swingSide) {
  const model::SoleOutline& o = fixture().robot.model.sole;
  const double sign = model::sideSign(swingSide);  // the swing foot's side of the support's
  double gap = INFINITY;
  for (double x : {o.frontM, -o.backM}) {
    for (double y : {sign * o.outerM, -sign * o.innerM}) {
      const Eigen::Vector2d world = swing.apply({x, y});
      const Eigen::Vector2d inSupport =
          Eigen::Rotation2Dd(-support.yaw) * (world - Eigen::Vector2d(support.x, support.y));
      gap = std::min(gap, sign * inSupport.y() - o.innerM);
    }
  }
  return gap;
}

}  // namespace naokick::walk::test

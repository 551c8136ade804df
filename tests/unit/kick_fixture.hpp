#pragma once
// The project's real kick config and the robot's foot front, loaded as the module loads them
// (beside motion_fixture.hpp's robot and motion config).

#include <filesystem>

#include "motion_fixture.hpp"
#include "naokick/kick/kick_body.hpp"
#include "naokick/kick/kick_config.hpp"
#include "naokick/model/robot_model.hpp"

namespace naokick::test {

inline const kick::KickConfig& kickConfig() {
  static const kick::KickConfig c =
      kick::loadKickConfig(std::filesystem::path(NAOKICK_CONFIG_DIR) / "kick.yaml");
  return c;
}

/// The right foot's front contour, fitted to nao_v6.yaml's foot_front points.
inline const model::FootContour& footFront() {
  static const model::RobotModel m =
      model::loadRobotModel(std::filesystem::path(NAOKICK_CONFIG_DIR) / "nao_v6.yaml");
  return m.footFront.contour;
}

/// What the kick planner needs of the real robot: the body, the stand, the speed fraction.
inline kick::KickBody realKickBody() {
  return {realRobot(), realConfig().stand.postureRad, realConfig().safety.speedFraction,
          realConfig().servoLeadS};
}

}  // namespace naokick::test

#pragma once
// Is the ball clear of the standing feet? A ball the robot would have to be standing in (the
// paper's grid has three: x = 0.12 m reaches back to 0.0875 m, and the contour's tip is at
// 0.1015 m) is no kick: the planner refuses it, and the step search looks for a stance that
// frees it. Seen from above, each foot is its sole outline with the front replaced by the
// contour x = f(y) (f at the fitted range's ends beyond it), as the physics body's foot is.

#include <Eigen/Core>

#include "naokick/kick/kick_config.hpp"
#include "naokick/model/robot_model.hpp"

namespace naokick::kick {

struct BallInFoot {
  double depthM = 0.0;  // how far the ball reaches into the foot's outline; ≤ 0: clear
  Side foot = Side::Right;
};

/// The deeper of the two standing feet (soles at (0, ±feet_apart/2) in {R}) for a ball of
/// kick.yaml's radius at `ballXyM` in {R}.
BallInFoot ballInStandingFeet(const KickConfig& config, const model::RobotModel& model,
                              const Eigen::Vector2d& ballXyM);

}  // namespace naokick::kick

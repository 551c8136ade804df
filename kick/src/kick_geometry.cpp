#include "naokick/kick/kick_geometry.hpp"

#include <cmath>

#include "naokick/model/rotation.hpp"

namespace naokick::kick {

double kickAngleRad(const Eigen::Vector3d& ballInRobot, const Eigen::Vector3d& targetInRobot) {
  return std::atan2(targetInRobot.y() - ballInRobot.y(), targetInRobot.x() - ballInRobot.x());
}

// R_B (6): a turn by θ about the vertical.
Eigen::Matrix3d ballFrameRotation(double thetaRad) { return model::rotZ(thetaRad); }

Eigen::Vector3d kickDirection(double thetaRad) {
  return {std::cos(thetaRad), std::sin(thetaRad), 0.0};
}

Eigen::Vector3d ballContactPoint(const Eigen::Vector3d& ballInRobot, double thetaRad,
                                 double ballRadiusM) {
  // (7) as written: p_Bo + R_B · ᴮp_Bc with ᴮp_Bc = (−r_B, 0, 0).
  return ballInRobot + ballFrameRotation(thetaRad) * Eigen::Vector3d(-ballRadiusM, 0.0, 0.0);
}

Side kickingLeg(const Eigen::Vector3d& ballInRobot) {
  return ballInRobot.y() < 0.0 ? Side::Right : Side::Left;
}

Eigen::Vector3d goalTarget(const GoalPostsInRobot& goal, Side kickingLeg, double insetFraction) {
  const bool aIsLeft = goal.postAM.y() >= goal.postBM.y();
  const Eigen::Vector2d& leftPost = aIsLeft ? goal.postAM : goal.postBM;
  const Eigen::Vector2d& rightPost = aIsLeft ? goal.postBM : goal.postAM;
  const Eigen::Vector2d target = kickingLeg == Side::Right
                                     ? leftPost + insetFraction * (rightPost - leftPost)
                                     : rightPost + insetFraction * (leftPost - rightPost);
  return {target.x(), target.y(), 0.0};
}

}  // namespace naokick::kick

#pragma once
// The kick's direction and the contact point on the ball, the paper's (5)–(7), and the rules
// that pick the kicking leg and the target on a goal. Everything in {R} (the paper's robot
// frame: on the ground midway between the sole origins, x forward, y left, z up), SI units.
// All functions are pure and real-time safe (fixed-size Eigen types, no allocation).

#include <Eigen/Core>

#include "naokick/model/robot_model.hpp"

namespace naokick::kick {

using model::Side;

/// θ, the angle of the kick direction K from x of {R}: atan2(p_Ty − p_Boy, p_Tx − p_Box).
/// This is the paper's (5), θ = tan⁻¹((p_Ty − p_Boy)/(p_Tx − p_Box)), with atan2 so that a
/// target behind or beside the ball keeps its quadrant. Only x and y are used.
double kickAngleRad(const Eigen::Vector3d& ballInRobot, const Eigen::Vector3d& targetInRobot);

/// R_B of (6): the ball frame {B} in {R}, Rz(θ).
Eigen::Matrix3d ballFrameRotation(double thetaRad);

/// K = (cos θ, sin θ, 0): the horizontal kick direction in {R}.
Eigen::Vector3d kickDirection(double thetaRad);

/// p_Bc of (7): p_Bo + R_B·(−r_B, 0, 0) = p_Bo − r_B·(cos θ, sin θ, 0), the point of the ball
/// the foot meets (on the ball's equator when p_Boz = r_B).
Eigen::Vector3d ballContactPoint(const Eigen::Vector3d& ballInRobot, double thetaRad,
                                 double ballRadiusM);

/// The paper's leg rule: p_Boy < 0 → the right leg kicks, otherwise (p_Boy ≥ 0) the left.
Side kickingLeg(const Eigen::Vector3d& ballInRobot);

/// A goal seen from the robot: its two posts' ground points in {R} (either order).
struct GoalPostsInRobot {
  Eigen::Vector2d postAM = Eigen::Vector2d::Zero();
  Eigen::Vector2d postBM = Eigen::Vector2d::Zero();
};

/// The target point on the goal for a kicking leg, by the paper's rule: the right leg kicks to
/// the goal's left side (the post with the larger y in {R}), the left leg to its right side.
/// The target is that post moved toward the other one by insetFraction of the goal width
/// (0 = on the post, 0.5 = the goal's centre), so the ball aims inside the post, not at it.
/// A fraction (not metres) keeps the aim the same part of the goal at any goal width.
/// z of the result is 0 (the ground); θ uses only x and y.
Eigen::Vector3d goalTarget(const GoalPostsInRobot& goal, Side kickingLeg, double insetFraction);

}  // namespace naokick::kick

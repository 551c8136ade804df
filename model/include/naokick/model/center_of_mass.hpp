#pragma once
// Whole-body centre of mass from the 25 joint angles (every link: legs, arms, head, torso) and
// the robot frame {R}. Real-time safe: fixed-size Eigen types, no allocation.

#include <Eigen/Geometry>

#include "naokick/model/forward_kinematics.hpp"
#include "naokick/model/robot_model.hpp"

namespace naokick::model {

/// The whole-body centre of mass in the torso frame, m. Real-time safe.
Eigen::Vector3d comInTorso(const RobotModel& model, const JointAngles& q);

/// {R}, the paper's robot frame, in the torso frame: on the ground at the midpoint between the
/// two sole frame origins, z up = the soles' normal, x forward = the soles' mean heading. Both
/// soles are taken to be flat on the ground (the mean of their normals is used). Real-time safe.
Eigen::Isometry3d robotFrameInTorso(const RobotModel& model, const JointAngles& q);

/// A point given in the torso frame, expressed in {R}. Real-time safe.
Eigen::Vector3d torsoPointInRobotFrame(const RobotModel& model, const JointAngles& q,
                                       const Eigen::Vector3d& pointInTorsoM);

/// The whole-body CoM in {R} (x, y: its ground projection; z: its height). Real-time safe.
Eigen::Vector3d comInRobotFrame(const RobotModel& model, const JointAngles& q);

/// The whole-body CoM in one sole's frame (x, y: its projection onto that sole's plane).
/// Real-time safe.
Eigen::Vector3d comInSole(const RobotModel& model, const JointAngles& q, Side side);

}  // namespace naokick::model

#pragma once
// Roll, pitch, yaw with R = Rz(yaw)·Ry(pitch)·Rx(roll), and elementary rotations. All real-time
// safe: fixed-size Eigen types, no allocation.

#include <Eigen/Geometry>

namespace naokick::model {

/// Rotation about x by `rad`. Real-time safe.
Eigen::Matrix3d rotX(double rad);
/// Rotation about y by `rad`. Real-time safe.
Eigen::Matrix3d rotY(double rad);
/// Rotation about z by `rad`. Real-time safe.
Eigen::Matrix3d rotZ(double rad);

/// R = Rz(yaw)·Ry(pitch)·Rx(roll). Real-time safe.
Eigen::Matrix3d rotationFromRpy(const Eigen::Vector3d& rollPitchYawRad);
/// (roll, pitch, yaw) of R = Rz(yaw)·Ry(pitch)·Rx(roll), pitch in [−π/2, π/2]. Real-time safe.
Eigen::Vector3d rpyFromRotation(const Eigen::Matrix3d& r);
/// A pose from a position (m) and roll, pitch, yaw (rad). Real-time safe.
Eigen::Isometry3d poseFromXyzRpy(const Eigen::Vector3d& positionM,
                                 const Eigen::Vector3d& rollPitchYawRad);
/// The angle of the rotation that takes `a` to `b` (rad, 0…π). Real-time safe.
double rotationAngleBetweenRad(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b);

}  // namespace naokick::model

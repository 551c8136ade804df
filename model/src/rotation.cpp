#include "naokick/model/rotation.hpp"

#include <cmath>

namespace naokick::model {

Eigen::Matrix3d rotX(double rad) {
  const double c = std::cos(rad);
  const double s = std::sin(rad);
  Eigen::Matrix3d r;
  r << 1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c;
  return r;
}

Eigen::Matrix3d rotY(double rad) {
  const double c = std::cos(rad);
  const double s = std::sin(rad);
  Eigen::Matrix3d r;
  r << c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c;
  return r;
}

Eigen::Matrix3d rotZ(double rad) {
  const double c = std::cos(rad);
  const double s = std::sin(rad);
  Eigen::Matrix3d r;
  r << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
  return r;
}

Eigen::Matrix3d rotationFromRpy(const Eigen::Vector3d& rpy) {
  return rotZ(rpy.z()) * rotY(rpy.y()) * rotX(rpy.x());
}

Eigen::Vector3d rpyFromRotation(const Eigen::Matrix3d& r) {
  const double pitch = std::atan2(-r(2, 0), std::hypot(r(0, 0), r(1, 0)));
  if (std::hypot(r(0, 0), r(1, 0)) < 1e-12) {
    // Gimbal lock (pitch ±π/2): only roll − yaw (or roll + yaw) is defined; put it all in roll.
    return {std::atan2(-r(1, 2), r(1, 1)), pitch, 0.0};
  }
  return {std::atan2(r(2, 1), r(2, 2)), pitch, std::atan2(r(1, 0), r(0, 0))};
}

Eigen::Isometry3d poseFromXyzRpy(const Eigen::Vector3d& positionM, const Eigen::Vector3d& rpyRad) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = rotationFromRpy(rpyRad);
  t.translation() = positionM;
  return t;
}

double rotationAngleBetweenRad(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  // Through the quaternion: accurate for tiny angles, unlike acos((trace − 1) / 2).
  const Eigen::Quaterniond q(a.transpose() * b);
  return 2.0 * std::atan2(q.vec().norm(), std::abs(q.w()));
}

}  // namespace naokick::model

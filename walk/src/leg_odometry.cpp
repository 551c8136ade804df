#include "naokick/walk/leg_odometry.hpp"

#include <cmath>
#include <numbers>

#include "naokick/model/forward_kinematics.hpp"

namespace naokick::walk {
namespace {

/// The FSRs' total under each foot (kg): left first.
std::array<double, 2> footLoadsKg(const lola::SensorFrame& s) {
  std::array<double, 2> load{};
  for (std::size_t i = 0; i < 8; ++i) load[i / 4] += s.fsr[i];
  return load;
}

/// The yaw rate about the world's vertical from the torso's gyro and its roll φ and pitch θ
/// (Z-Y-X Euler rates: ψ̇ = (sin φ ω_y + cos φ ω_z) / cos θ).
double yawRateRadPerS(const lola::SensorFrame& s) {
  const double roll = s.angles[0];
  const double pitch = s.angles[1];
  return (std::sin(roll) * s.gyroscope[1] + std::cos(roll) * s.gyroscope[2]) / std::cos(pitch);
}

}  // namespace

GroundPose groundPoseOf(const Eigen::Isometry3d& pose) {
  const Eigen::Matrix3d& r = pose.linear();
  return {pose.translation().x(), pose.translation().y(), std::atan2(r(1, 0), r(0, 0))};
}

nlohmann::json odometryJson(const OdometryEstimate& e) {
  constexpr double kDeg = 180.0 / std::numbers::pi;
  return {{"torso", {e.torso.x, e.torso.y, e.torso.yaw * kDeg}},
          {"legs_yaw_deg", e.legsYawRad * kDeg},
          {"path_m", e.pathM},
          {"support_changes", e.supportChanges},
          {"frames", e.updates}};
}

void LegOdometry::start(const Eigen::Isometry3d& torsoInSole) {
  // The first frame's torso is the origin, heading 0: the sole sits where that puts it.
  const GroundPose t = groundPoseOf(torsoInSole);
  soleXY_ = -(Eigen::Rotation2Dd(-t.yaw) * Eigen::Vector2d(t.x, t.y));
  soleLegsYawRad_ = -t.yaw;
}

void LegOdometry::changeSupport(const Eigen::Isometry3d& newSoleInOldSole, double oldSoleYawRad) {
  const GroundPose step = groundPoseOf(newSoleInOldSole);
  const GroundPose newSole = GroundPose{soleXY_.x(), soleXY_.y(), oldSoleYawRad}.then(step);
  soleXY_ = {newSole.x, newSole.y};
  soleLegsYawRad_ += step.yaw;
  estimate_.support = model::otherSide(estimate_.support);
  ++estimate_.supportChanges;
}

void LegOdometry::place(const Eigen::Isometry3d& torsoInSole) {
  const GroundPose t = groundPoseOf(torsoInSole);
  const double soleYawRad = estimate_.torso.yaw - t.yaw;
  const Eigen::Vector2d xy = soleXY_ + Eigen::Rotation2Dd(soleYawRad) * Eigen::Vector2d(t.x, t.y);
  if (estimate_.updates > 1) {
    estimate_.pathM += (xy - Eigen::Vector2d(estimate_.torso.x, estimate_.torso.y)).norm();
  }
  estimate_.torso.x = xy.x();
  estimate_.torso.y = xy.y();
  estimate_.legsYawRad = soleLegsYawRad_ + t.yaw;
}

void LegOdometry::update(const lola::SensorFrame& sensors, double dtS) {
  model::JointAngles q{};
  for (std::size_t i = 0; i < q.size(); ++i) q[i] = sensors.position[i];
  const auto soleInTorso = [&](model::Side side) {
    return model::soleInTorso(model_, side, model::legAngles(q, side));
  };
  Eigen::Isometry3d torsoInSole = soleInTorso(estimate_.support).inverse();
  if (estimate_.updates == 0) {
    start(torsoInSole);
  } else {
    estimate_.torso.yaw += yawRateRadPerS(sensors) * dtS;
  }
  ++estimate_.updates;
  const std::array<double, 2> load = footLoadsKg(sensors);
  const double total = load[0] + load[1];
  const model::Side next = model::otherSide(estimate_.support);
  if (total >= kMinLoadKg && load[model::sideIndex(next)] > kSupportShare * total) {
    const Eigen::Isometry3d nextSoleInTorso = soleInTorso(next);
    changeSupport(torsoInSole * nextSoleInTorso,
                  estimate_.torso.yaw - groundPoseOf(torsoInSole).yaw);
    torsoInSole = nextSoleInTorso.inverse();
  }
  place(torsoInSole);
}

}  // namespace naokick::walk

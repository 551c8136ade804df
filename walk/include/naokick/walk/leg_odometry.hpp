#pragma once
// The walk's odometry: how far the robot has moved since the first frame, estimated each tick
// from what the body measures. The torso is placed on the support sole by the forward kinematics
// of the measured leg joints (the sole assumed flat and still on the ground); the support passes
// to the other foot when its FSRs carry most of the weight, and the new sole is placed from the
// old one by the same kinematics. The heading is the gyro's yaw rate integrated: a sole that
// spins on the carpet under load turns the robot without a joint seeing it. The heading the legs
// alone give is kept beside it. Real-time safe: two leg FKs per tick, no allocation.

#include <cstdint>
#include <nlohmann/json.hpp>

#include "naokick/lola/frames.hpp"
#include "naokick/model/robot_model.hpp"
#include "naokick/model/side.hpp"
#include "naokick/walk/footsteps.hpp"

namespace naokick::walk {

struct OdometryEstimate {
  GroundPose torso;         // the torso's ground pose in the first frame's, heading by gyro
  double legsYawRad = 0.0;  // the heading the leg kinematics alone give
  double pathM = 0.0;       // the torso's path on the ground
  std::uint64_t supportChanges = 0;
  model::Side support = model::Side::Left;
  std::uint64_t updates = 0;
};

class LegOdometry {
 public:
  /// Keeps a reference to `model`: it must outlive the odometry.
  explicit LegOdometry(const model::RobotModel& model) : model_(model) {}
  /// Real-time. One measured frame, `dtS` after the previous one.
  void update(const lola::SensorFrame& sensors, double dtS);
  const OdometryEstimate& estimate() const { return estimate_; }

  /// The other foot takes the support when it carries more than this share of the FSRs' total…
  static constexpr double kSupportShare = 0.6;
  /// … and the total is at least this (kg): a robot held in the air keeps its support.
  static constexpr double kMinLoadKg = 1.0;

 private:
  void start(const Eigen::Isometry3d& torsoInSole);
  /// The other sole takes the support, placed from the old one (its heading by gyro given).
  void changeSupport(const Eigen::Isometry3d& newSoleInOldSole, double oldSoleYawRad);
  /// The torso from the support sole, the heading already updated.
  void place(const Eigen::Isometry3d& torsoInSole);

  const model::RobotModel& model_;
  OdometryEstimate estimate_;
  Eigen::Vector2d soleXY_ = Eigen::Vector2d::Zero();  // the support sole, in the first frame
  double soleLegsYawRad_ = 0.0;  // its heading by the legs alone (by gyro: derived each tick)
};

/// The estimate for the report: torso [x, y, yaw_deg], legs_yaw_deg, path_m, support changes.
/// Not real-time safe (allocates).
[[nodiscard]] nlohmann::json odometryJson(const OdometryEstimate& e);

/// The ground pose (x, y, yaw about z) of a 3D pose seen from above.
GroundPose groundPoseOf(const Eigen::Isometry3d& pose);

}  // namespace naokick::walk

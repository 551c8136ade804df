#pragma once
// Where the physics body's torso went while the client ran: its ground pose (x, y, yaw) at the
// release and at the last frame, and the length of the path between, in the world frame (the
// stand's {R} at the start). What a walk is judged by against its planned odometry.

#include <Eigen/Geometry>
#include <array>
#include <cmath>

#include "naokick/model/rotation.hpp"

namespace naokick::physics {

/// x (m), y (m), yaw (rad) of a torso pose seen from above.
using GroundPose3 = std::array<double, 3>;

class TorsoTrack {
 public:
  void add(const Eigen::Isometry3d& torsoInWorld) {
    const GroundPose3 p{torsoInWorld.translation().x(), torsoInWorld.translation().y(),
                        model::rpyFromRotation(torsoInWorld.linear()).z()};
    if (count_ == 0) {
      start_ = p;
    } else {
      pathM_ += std::hypot(p[0] - end_[0], p[1] - end_[1]);
      turnRad_ += std::remainder(p[2] - end_[2], 2.0 * M_PI);
    }
    end_ = p;
    ++count_;
  }
  bool empty() const { return count_ == 0; }
  const GroundPose3& start() const { return start_; }
  /// The last pose, its yaw unwrapped from the start's (a turn past 180° stays one).
  GroundPose3 end() const { return {end_[0], end_[1], start_[2] + turnRad_}; }
  double pathM() const { return pathM_; }

 private:
  GroundPose3 start_{}, end_{};
  double pathM_ = 0.0;
  double turnRad_ = 0.0;
  std::size_t count_ = 0;
};

}  // namespace naokick::physics

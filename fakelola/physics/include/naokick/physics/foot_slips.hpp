#pragma once
// How far each foot slid on the ground while it bore weight: what a walk's odometry loses to
// the carpet, and what a push makes of the stand. The rule, one tick (12 ms frame) at a time:
// a sole bears weight when its contact's normal force is at least kBearingWeightFraction of the
// body's weight; over a tick that starts and ends with the sole bearing weight, its slip is the
// horizontal distance moved by the sole's material point under its centre of pressure at the
// tick's start. A sole tipping about an edge or turning about its centre of pressure therefore
// slips nothing; a sole landing or lifting (under the fraction) is a swing, not a slip. How far
// a bearing sole turned about the vertical is kept beside it: a walk's heading drifts by that.

#include <Eigen/Geometry>
#include <array>

#include "naokick/physics/sim_body.hpp"

namespace naokick::physics {

/// A choice, not a measured figure: below a fifth of the weight a landing or lifting sole
/// scuffs along the floor while the other foot carries the body.
inline constexpr double kBearingWeightFraction = 0.2;

class FootSlips {
 public:
  /// `bearingN`: the normal force from which a sole bears weight.
  explicit FootSlips(double bearingN) : bearingN_(bearingN) {}

  /// One tick's end: each sole's contact (left, right) and each foot's frame in the world.
  void add(const std::array<SoleContact, 2>& soles, const std::array<Eigen::Isometry3d, 2>& feet);

  /// The sum of one foot's slips (m; 0: left, 1: right).
  double slipM(int foot) const { return side_[foot].slipM; }
  /// The largest slip of one foot in one tick (m).
  double maxStepM(int foot) const { return side_[foot].maxStepM; }
  /// One foot's turn about the vertical over the same ticks, summed with its sign (rad, +
  /// counter-clockwise): its twist on the floor, not its jitter.
  double turnRad(int foot) const { return side_[foot].turnRad; }
  /// How many ticks one foot bore weight at both ends of.
  long bearingTicks(int foot) const { return side_[foot].bearingTicks; }

 private:
  struct Side {
    bool have = false;  // a previous tick end
    bool bore = false;
    Eigen::Vector3d copInFootM = Eigen::Vector3d::Zero();  // the material point, foot frame
    Eigen::Vector3d copInWorldM = Eigen::Vector3d::Zero();
    double yawRad = 0.0;  // the foot's, at the last tick end
    double slipM = 0.0;
    double turnRad = 0.0;
    double maxStepM = 0.0;
    long bearingTicks = 0;
  };
  double bearingN_;
  std::array<Side, 2> side_{};
};

}  // namespace naokick::physics

#pragma once
// Balance in single support: the kick is planned statically (the CoM over the support sole),
// but lifting and swinging a leg in 0.2 s pushes the body; with 10 mm of CoM margin a few
// hundredths of a radian of roll tip the support foot onto its edge (seen in the physics body,
// issue 7). This feeds the torso's measured tilt and rate (LoLA's Angles and Gyroscope) back
// into the support leg's ankle and hip: the error is the measured torso roll/pitch minus the
// roll/pitch the planned pose gives with the support sole flat on the ground.
//
// It acts only while the IMU is alive: a kinematic stand-in (fakelola --echo) reports exactly
// zero gyro and angles, and feeding that back would bend the kick. Real-time safe.

#include <Eigen/Core>
#include <array>
#include <optional>

#include "naokick/lola/frames.hpp"
#include "naokick/model/joint_trajectory.hpp"
#include "naokick/model/robot_model.hpp"
#include "naokick/motion/motion_config.hpp"

namespace naokick::motion {

class StanceBalance {
 public:
  StanceBalance(const BalanceConfig& config, const model::RobotModel& model);

  /// Watches the IMU; call every tick with the sensor frame.
  void observe(const lola::SensorFrame& sensors);
  /// Adds the correction to the support leg of `q` (the planned pose) when `support` is a
  /// single support and the balance is on and the IMU alive; `zmpInSoleM` is the plan's ZMP for
  /// the pose the sensors answer (none: no CoP term). With both feet down a leg keeps what it
  /// had, let go by release_per_frame a frame; a leg in the air has none. Returns the support
  /// leg's correction's size (0 in double support).
  double apply(JointAngles& q, Support support, const lola::SensorFrame& sensors,
               const std::optional<Eigen::Vector2d>& zmpInSoleM = std::nullopt);

  bool imuLive() const { return imuLive_; }
  double maxCorrectionRad() const { return maxApplied_; }
  /// The largest distance the support foot's CoP came from the plan's ZMP, past the dead band.
  double maxCopErrorM() const { return maxCopError_; }

 private:
  /// The support foot's measured CoP less the plan's ZMP, past the dead band; zero without a
  /// plan's ZMP, with unloaded FSRs or while the swing foot still bears weight.
  Eigen::Vector2d copError(model::Side side, const lola::SensorFrame& sensors,
                           const std::optional<Eigen::Vector2d>& zmpInSoleM);
  void distribute(JointAngles& q, model::Side side, double roll, double pitch) const;
  /// Lets go of a share of each leg's correction but the support's, and applies what is left.
  void release(JointAngles& q, Support support);

  struct Correction {
    double roll = 0.0;
    double pitch = 0.0;
  };

  BalanceConfig config_;
  const model::RobotModel& model_;
  bool imuLive_ = false;
  double maxApplied_ = 0.0;
  double maxCopError_ = 0.0;
  std::array<Correction, 2> held_{};  // each leg's (left, right) as last applied
};

}  // namespace naokick::motion

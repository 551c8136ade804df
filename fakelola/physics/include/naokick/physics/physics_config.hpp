#pragma once
// The simulated body's settings (config/physics.yaml): clock, servos, field, ball, IMU.
// The NAO's geometry, masses and motors come from nao_v6.yaml and its limits from joints.yaml.

#include <Eigen/Core>
#include <array>
#include <filesystem>

#include "naokick/lola/joints.hpp"

namespace naokick::physics {

inline constexpr double kGravityMps2 = 9.81;  // the scene's gravity

struct PhysicsConfig {
  double timestepS = 0.001;
  int commandDelayFrames = 3;
  double releaseStiffness = 0.5;
  double fallTiltDeg = 45.0;
  double positionGainPerStall = 20.0;
  double dampingS = 0.012;
  double jointDampingNms = 0.05;
  double groundFriction = 1.0;
  double contactTimeConstS = 0.004;           // MuJoCo solref of the soles on the floor
  double frictionImpedanceRatio = 10.0;       // MuJoCo impratio: how much harder friction is
  double ballRollingDecelerationMps2 = 0.30;  // a rolling ball's constant deceleration
  double ballRadiusM = 0.0325;
  double ballMassKg = 0.055;
  double ballSlidingFriction = 0.6;
  double footBallContactTimeConstS = 0.002;  // MuJoCo solref of a foot front on the ball
  double footBallRestitution = 0.0;          // 0: inelastic
  double footBallFriction = 0.3;
  Eigen::Vector3d accelerometerInTorsoM = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyrometerInTorsoM = Eigen::Vector3d::Zero();
  /// The gyro sent each frame: the mean rate over the frame's physics steps (an IMU's low-pass
  /// filter, estimated) instead of the last step's sample.
  bool gyroFrameMean = false;

  /// Physics steps per 12 ms LoLA frame.
  int stepsPerFrame() const;
  /// The ball's moment of inertia over m r²: a thin-walled ball, 2/3.
  static constexpr double kBallInertiaRatio = 2.0 / 3.0;
  /// MuJoCo's rolling friction (m, a lever arm) that slows a ball rolling without slipping by
  /// ballRollingDecelerationMps2: the torque μ_r·m·g takes a·m·r·(1 + I/(m r²)).
  double ballRollingFrictionM() const;
  /// The foot–ball contact's damping ratio (MuJoCo solref's second number) for the stated
  /// restitution e: 1 (critical, no bounce) at e = 0, else −ln e / √(π² + ln² e), so that a
  /// spring–damper's rebound over approach speed is e.
  double footBallDampingRatio() const;
  /// The foot–ball contact's time constant (solref's first number): MuJoCo's contact stiffness
  /// is 1/(d² τ² ζ²), so τ = footBallContactTimeConstS / ζ keeps the inelastic contact's
  /// stiffness and only lowers the damping; at the stated time constant and ζ < 1 the contact
  /// would be stiffer, its bounce shorter than a physics step (a 1 m/s ball came back at 3.4).
  double footBallContactTimeS() const { return footBallContactTimeConstS / footBallDampingRatio(); }
};

/// Loads physics.yaml. Throws config::ConfigError naming the file and the key at fault.
PhysicsConfig loadPhysicsConfig(const std::filesystem::path& file);

}  // namespace naokick::physics

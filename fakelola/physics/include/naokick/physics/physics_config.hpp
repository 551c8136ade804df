#pragma once
// The simulated body's settings (config/physics.yaml): clock, servos, motors, field, ball, IMU.
// The NAO's geometry and masses come from nao_v6.yaml and its limits from joints.yaml.

#include <Eigen/Core>
#include <array>
#include <filesystem>

#include "naokick/lola/joints.hpp"

namespace naokick::physics {

struct MotorClass {
  double stallTorqueNm = 0.0;  // at the joint
  double armatureKgM2 = 0.0;   // reflected rotor inertia
};

enum class Motor : std::uint8_t { LegA, LegB, ArmA, ArmB, Wrist };
inline constexpr std::size_t kMotorCount = 5;

/// Which motor and gear drive each LoLA joint (Aldebaran's motor table).
Motor motorOf(lola::Joint j);

struct PhysicsConfig {
  double timestepS = 0.001;
  int commandDelayFrames = 3;
  double releaseStiffness = 0.5;
  double fallTiltDeg = 45.0;
  double positionGainPerStall = 20.0;
  double dampingS = 0.012;
  double jointDampingNms = 0.05;
  std::array<MotorClass, kMotorCount> motors{};
  double groundFriction = 1.0;
  double contactTimeConstS = 0.004;      // MuJoCo solref of the soles on the floor
  double frictionImpedanceRatio = 10.0;  // MuJoCo impratio: how much harder friction is
  double ballRollingFrictionM = 0.003;
  double ballRadiusM = 0.0325;
  double ballMassKg = 0.055;
  double ballSlidingFriction = 0.6;
  double footBallContactTimeConstS = 0.002;  // MuJoCo solref of a foot front on the ball
  double footBallDampingRatio = 1.0;
  double footBallFriction = 0.3;
  Eigen::Vector3d accelerometerInTorsoM = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyrometerInTorsoM = Eigen::Vector3d::Zero();

  const MotorClass& motor(lola::Joint j) const {
    return motors[static_cast<std::size_t>(motorOf(j))];
  }
  /// Physics steps per 12 ms LoLA frame.
  int stepsPerFrame() const;
};

/// Loads physics.yaml. Throws config::ConfigError naming the file and the key at fault.
PhysicsConfig loadPhysicsConfig(const std::filesystem::path& file);

}  // namespace naokick::physics

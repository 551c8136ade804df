#pragma once
// The NAO v6's joint motors (nao_v6.yaml `motors`): which motor and gear drive each joint, the
// stall torque at the joint and the rotor's inertia reflected through the gear. With the no-load
// speeds of joints.yaml they give a motor's torque–speed line: stall × (1 − |ω| / ω₀) while it
// drives the motion. Read by the kick planner (can the swing leg's motors follow the plan?) and
// by the physics body (its servos), so that both use the same figures.

#include <array>
#include <cstdint>

#include "naokick/config/yaml_reader.hpp"
#include "naokick/lola/joints.hpp"

namespace naokick::model {

struct MotorClass {
  double stallTorqueNm = 0.0;         // at the joint: the motor's stall torque × the gear ratio
  double reflectedInertiaKgM2 = 0.0;  // the rotor's inertia × the gear ratio²
};

enum class Motor : std::uint8_t { LegA, LegB, ArmA, ArmB, Wrist };
inline constexpr std::size_t kMotorCount = 5;

/// Which motor and gear drive each LoLA joint (Aldebaran's motor table).
Motor motorOf(lola::Joint j);

struct Motors {
  std::array<MotorClass, kMotorCount> classes{};
  const MotorClass& of(lola::Joint j) const {
    return classes[static_cast<std::size_t>(motorOf(j))];
  }
};

/// The torque–speed line: what a motor of this stall torque and no-load speed gives toward
/// `torqueNm` while the joint turns at `speedRadPerS`. Driving along the motion, back-EMF
/// leaves stall × max(0, 1 − |ω|/ω₀); against it (braking) the whole stall torque is there.
double motorTorqueLimitNm(double stallTorqueNm, double noLoadSpeedRadPerS, double torqueNm,
                          double speedRadPerS);

/// Reads nao_v6.yaml's `motors` section. Throws config::ConfigError naming the key at fault.
Motors readMotors(const config::YamlNode& motors);

}  // namespace naokick::model

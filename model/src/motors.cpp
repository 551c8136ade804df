#include "naokick/model/motors.hpp"

#include <algorithm>
#include <cmath>

namespace naokick::model {

using lola::Joint;

Motor motorOf(Joint j) {
  switch (j) {
    case Joint::LHipYawPitch:
    case Joint::LHipRoll:
    case Joint::RHipRoll:
    case Joint::LAnkleRoll:
    case Joint::RAnkleRoll:
      return Motor::LegA;
    case Joint::LHipPitch:
    case Joint::RHipPitch:
    case Joint::LKneePitch:
    case Joint::RKneePitch:
    case Joint::LAnklePitch:
    case Joint::RAnklePitch:
      return Motor::LegB;
    case Joint::HeadYaw:
    case Joint::LShoulderPitch:
    case Joint::RShoulderPitch:
    case Joint::LElbowYaw:
    case Joint::RElbowYaw:
      return Motor::ArmA;
    case Joint::HeadPitch:
    case Joint::LShoulderRoll:
    case Joint::RShoulderRoll:
    case Joint::LElbowRoll:
    case Joint::RElbowRoll:
      return Motor::ArmB;
    default:
      return Motor::Wrist;  // WristYaw, Hand
  }
}

double motorTorqueLimitNm(double stallTorqueNm, double noLoadSpeedRadPerS, double torqueNm,
                          double speedRadPerS) {
  const bool driving = torqueNm * speedRadPerS > 0.0;
  const double share =
      driving ? std::max(0.0, 1.0 - std::abs(speedRadPerS) / noLoadSpeedRadPerS) : 1.0;
  return stallTorqueNm * share;
}

Motors readMotors(const config::YamlNode& motors) {
  const std::array<const char*, kMotorCount> names{"leg_a", "leg_b", "arm_a", "arm_b", "wrist"};
  Motors out;
  for (std::size_t i = 0; i < kMotorCount; ++i) {
    const config::YamlNode m = motors.child(names[i]);
    out.classes[i].stallTorqueNm = m.number("stall_torque_nm", 0.01, 100.0);
    out.classes[i].reflectedInertiaKgM2 = m.number("reflected_inertia_kgm2", 0.0, 1.0);
  }
  return out;
}

}  // namespace naokick::model

#pragma once
// The values of a real NAO v6 sitting with stiffness off (tests/fixtures/lola-sensor-sitting.json,
// from NaoTH's recorded frame), built into fakelola so that the binary needs no test data.
// A unit test checks these constants against the fixture.

#include <array>
#include <string_view>

#include "naokick/lola/frames.hpp"
#include "naokick/lola/joints.hpp"

namespace naokick::fakelola {

/// The fixture's measured Position (rad), LoLA joint order. Some entries lie slightly outside
/// the joint limits (the knees, RElbowRoll): EchoBody clamps them.
lola::JointArray<float> sittingPosition();
/// The fixture's Temperature (°C).
lola::JointArray<float> sittingTemperature();
/// The fixture's Battery: Charge, Status, Current, Temperature.
lola::Battery sittingBattery();
/// The fixture's RobotConfig: BodyId, BodyVersion, HeadId, HeadVersion.
std::array<std::string_view, 4> sittingRobotConfig();

/// The NAO v6's total mass (kg, nao-v6-facts.md §3); standing still it rests on the 8 FSRs.
inline constexpr float kRobotMassKg = 5.36F;
/// LoLA's accelerometer upright and still: z ≈ −9.81 (LoLA's sign convention, facts §1).
inline constexpr float kGravityZ = -9.81F;
/// What the sonars read with nothing in front of them (m), as in the fixture.
inline constexpr float kSonarFreeM = 0.2F;

/// A sensor frame with everything but Position, Stiffness and Touch filled in: the fixture's
/// Temperature, Battery and RobotConfig, Status 0, Current 0, an upright still torso
/// (Accelerometer (0, 0, −9.81), Gyroscope 0, Angles 0), the weight spread equally over the
/// 8 FSRs, Sonar 0.2 m.
lola::SensorFrame standingStillTemplate();

}  // namespace naokick::fakelola

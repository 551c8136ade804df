#include "naokick/fakelola/sitting_pose.hpp"

namespace naokick::fakelola {

lola::JointArray<float> sittingPosition() {
  return {{0.00302601F, 0.54913F,    0.544528F, 0.0674541F, -1.45734F, -0.0122299F, -0.122762F,
           -0.513848F,  -0.30369F,   -1.44038F, 2.13375F,   -1.21497F, 0.024586F,   0.222472F,
           -1.43126F,   2.1231F,     -1.20568F, 0.0322559F, 0.503194F, -0.0276539F, 1.58305F,
           0.024586F,   -0.0997519F, 0.0188F,   0.036F}};
}

lola::JointArray<float> sittingTemperature() {
  return {{38.0F, 40.0F, 38.0F, 38.0F, 38.0F, 38.0F, 38.0F, 33.0F, 27.0F,
           27.0F, 27.0F, 27.0F, 27.0F, 27.0F, 27.0F, 27.0F, 27.0F, 27.0F,
           38.0F, 38.0F, 38.0F, 38.0F, 38.0F, 38.0F, 38.0F}};
}

lola::Battery sittingBattery() { return {0.99F, -32552.0F, 0.016F, 3.6F}; }

std::array<std::string_view, 4> sittingRobotConfig() {
  return {"P0000073A03S83I00011", "6.0.0", "P0000074A03S84F00006", "6.0.0"};
}

lola::SensorFrame standingStillTemplate() {
  lola::SensorFrame f;
  f.position = sittingPosition();
  f.temperature = sittingTemperature();
  f.battery = sittingBattery();
  const auto config = sittingRobotConfig();
  for (std::size_t i = 0; i < config.size(); ++i) f.robotConfig[i].assign(config[i]);
  f.accelerometer = {0.0F, 0.0F, kGravityZ};
  f.fsr.fill(kRobotMassKg / static_cast<float>(f.fsr.size()));
  f.sonar = {kSonarFreeM, kSonarFreeM};
  return f;  // Current, Status, Gyroscope, Angles, Touch, Stiffness: zero
}

}  // namespace naokick::fakelola

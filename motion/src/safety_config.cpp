#include "safety_config.hpp"

#include <cmath>

#include "number_fields.hpp"

namespace naokick::motion {

using config::YamlNode;
using lola::Joint;

PlausibilityConfig loadPlausibility(const YamlNode& p) {
  using C = PlausibilityConfig;
  C c;
  readNumbers(p, c,
              {{"joint_range_margin_rad", &C::jointRangeMarginRad, 0.0, 1.0},
               {"joint_speed_margin", &C::jointSpeedMargin, 1.0, 100.0},
               {"max_acceleration_m_s2", &C::maxAccelerationMPerS2, 10.0, 1000.0},
               {"max_gyro_rad_s", &C::maxGyroRadPerS, 1.0, 1000.0},
               {"fsr_mass_margin", &C::fsrMassMargin, 1.0, 100.0},
               {"min_temperature_c", &C::minTemperatureC, -100.0, 20.0},
               {"max_temperature_c", &C::maxTemperatureC, 80.0, 500.0}});
  return c;
}

DeadlineConfig loadDeadline(const YamlNode& d) {
  using C = DeadlineConfig;
  C c;
  readNumbers(d, c,
              {{"margin_s", &C::marginS, 0.1, 10.0}, {"max_path_s", &C::maxPathS, 1.0, 60.0}});
  return c;
}

RobotLimitsConfig loadRobotLimits(const YamlNode& r) {
  RobotLimitsConfig c;
  c.temperatureWarnC = r.number("temperature_warn_c", 30.0, 120.0);
  c.temperatureCriticalC = r.number("temperature_critical_c", c.temperatureWarnC, 120.0);
  auto whole = [&r](const char* key, double lo, double hi) {
    const double v = r.number(key, lo, hi);
    if (v != std::round(v)) r.child(key).fail("must be a whole number");
    return static_cast<int>(v);
  };
  c.statusWarn = whole("status_warn", 1, 3);
  c.statusCritical = whole("status_critical", c.statusWarn, 3);
  c.batteryWarn = r.number("battery_warn", 0.0, 1.0);
  c.batteryCritical = r.number("battery_critical", 0.0, c.batteryWarn);
  c.confirmFrames = whole("confirm_frames", 1, 10000);
  return c;
}

FallConfig loadFall(const YamlNode& f, const model::JointLimits& limits) {
  FallConfig c;
  c.enabled = f.boolean("enabled");
  c.tiltRad = f.number("tilt_rad", 0.2, 1.5);
  c.confirmFrames = f.integer("confirm_frames", 1, 100);
  c.legStiffness = f.number("leg_stiffness", 0.0, 1.0);
  c.upperStiffness = f.number("upper_stiffness", 0.0, 1.0);
  c.holdS = f.number("hold_s", 0.0, 10.0);
  auto inLimits = [&](const char* key, Joint j) {
    const auto& l = limits[j];
    return f.number(key, l.minRad, l.maxRad);
  };
  c.headPitchFallingForwardRad = inLimits("head_pitch_falling_forward_rad", Joint::HeadPitch);
  c.headPitchFallingBackwardRad = inLimits("head_pitch_falling_backward_rad", Joint::HeadPitch);
  // The left arm's; the right one is mirrored, so both must be inside both arms' limits.
  c.shoulderPitchRad = inLimits("shoulder_pitch_rad", Joint::LShoulderPitch);
  c.shoulderRollRad = inLimits("shoulder_roll_rad", Joint::LShoulderRoll);
  c.elbowYawRad = inLimits("elbow_yaw_rad", Joint::LElbowYaw);
  c.elbowRollRad = inLimits("elbow_roll_rad", Joint::LElbowRoll);
  if (!limits[Joint::RShoulderRoll].contains(-c.shoulderRollRad))
    f.child("shoulder_roll_rad").fail("mirrored, it is outside RShoulderRoll's limits");
  if (!limits[Joint::RElbowRoll].contains(-c.elbowRollRad))
    f.child("elbow_roll_rad").fail("mirrored, it is outside RElbowRoll's limits");
  return c;
}

}  // namespace naokick::motion

#include "safety_config.hpp"

#include <cmath>

namespace naokick::motion {

using config::YamlNode;
using lola::Joint;

PlausibilityConfig loadPlausibility(const YamlNode& p) {
  PlausibilityConfig c;
  c.jointRangeMarginRad = p.number("joint_range_margin_rad", 0.0, 1.0);
  c.jointSpeedMargin = p.number("joint_speed_margin", 1.0, 100.0);
  c.maxAccelerationMPerS2 = p.number("max_acceleration_m_s2", 10.0, 1000.0);
  c.maxGyroRadPerS = p.number("max_gyro_rad_s", 1.0, 1000.0);
  c.fsrMassMargin = p.number("fsr_mass_margin", 1.0, 100.0);
  c.minTemperatureC = p.number("min_temperature_c", -100.0, 20.0);
  c.maxTemperatureC = p.number("max_temperature_c", 80.0, 500.0);
  return c;
}

DeadlineConfig loadDeadline(const YamlNode& d) {
  DeadlineConfig c;
  c.marginS = d.number("margin_s", 0.1, 10.0);
  c.maxPathS = d.number("max_path_s", 1.0, 60.0);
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
  c.confirmFrames = static_cast<int>(f.number("confirm_frames", 1, 100));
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

#include "naokick/motion/plausibility.hpp"

#include <cmath>
#include <numeric>

namespace naokick::motion {

std::string_view implausibleFieldName(ImplausibleField f) {
  switch (f) {
    case ImplausibleField::None:
      return "none";
    case ImplausibleField::Position:
      return "position";
    case ImplausibleField::Speed:
      return "speed";
    case ImplausibleField::Accelerometer:
      return "accelerometer";
    case ImplausibleField::Gyroscope:
      return "gyroscope";
    case ImplausibleField::Angles:
      return "angles";
    case ImplausibleField::Fsr:
      return "fsr";
    case ImplausibleField::Temperature:
      return "temperature";
    case ImplausibleField::Status:
      return "status";
    case ImplausibleField::Battery:
      return "battery";
    case ImplausibleField::Count:
      break;
  }
  return "?";
}

namespace {

template <std::size_t N>
float magnitude(const std::array<float, N>& v) {
  float sq = 0.0F;
  for (float x : v) sq += x * x;
  return std::sqrt(sq);
}

/// Not finite or beyond `limit`: the magnitude (or the non-finite value itself).
bool beyond(float magnitudeOrValue, double limit) {
  return !std::isfinite(magnitudeOrValue) || static_cast<double>(magnitudeOrValue) > limit;
}

}  // namespace

PlausibilityCheck::PlausibilityCheck(const model::JointLimits& limits,
                                     const PlausibilityConfig& config, double robotMassKg)
    : config_(config), maxFsrSumKg_(static_cast<float>(robotMassKg * config.fsrMassMargin)) {
  for (std::size_t i = 0; i < lola::kJointCount; ++i) {
    minRad_[i] = static_cast<float>(limits[i].minRad - config.jointRangeMarginRad);
    maxRad_[i] = static_cast<float>(limits[i].maxRad + config.jointRangeMarginRad);
    maxStepRad_[i] = static_cast<float>(limits[i].maxStepRad(config.jointSpeedMargin));
  }
}

PlausibilityFault PlausibilityCheck::judgeJoints(const lola::SensorFrame& f) const {
  for (std::size_t i = 0; i < lola::kJointCount; ++i) {
    const float q = f.position[i];
    const int joint = static_cast<int>(i);
    // Written so that NaN fails too.
    if (!(q >= minRad_[i] && q <= maxRad_[i])) return {ImplausibleField::Position, joint, q};
    const float t = f.temperature[i];
    if (!(t >= config_.minTemperatureC && t <= config_.maxTemperatureC))
      return {ImplausibleField::Temperature, joint, t};
    if (f.status[i] > 3) return {ImplausibleField::Status, joint, static_cast<float>(f.status[i])};
  }
  if (!hasReference_) return {};
  const auto cycles = static_cast<float>(cyclesSinceReference_);
  for (std::size_t i = 0; i < lola::kJointCount; ++i) {
    if (std::abs(f.position[i] - reference_[i]) > maxStepRad_[i] * cycles)
      return {ImplausibleField::Speed, static_cast<int>(i), f.position[i]};
  }
  return {};
}

PlausibilityFault PlausibilityCheck::judgeBody(const lola::SensorFrame& f) const {
  const float acc = magnitude(f.accelerometer);
  if (beyond(acc, config_.maxAccelerationMPerS2)) return {ImplausibleField::Accelerometer, -1, acc};
  const float gyro = magnitude(f.gyroscope);
  if (beyond(gyro, config_.maxGyroRadPerS)) return {ImplausibleField::Gyroscope, -1, gyro};
  for (float a : f.angles) {
    if (!(std::abs(a) <= 3.2F)) return {ImplausibleField::Angles, -1, a};  // ±π and rounding
  }
  const float fsr = std::accumulate(f.fsr.begin(), f.fsr.end(), 0.0F);
  if (!(fsr >= -1.0F && fsr <= maxFsrSumKg_)) return {ImplausibleField::Fsr, -1, fsr};
  const float charge = f.battery.charge;
  if (!(charge >= 0.0F && charge <= 1.0F)) return {ImplausibleField::Battery, -1, charge};
  return {};
}

PlausibilityFault PlausibilityCheck::judge(const lola::SensorFrame& f) {
  PlausibilityFault fault = judgeJoints(f);
  if (fault.ok()) fault = judgeBody(f);
  if (!fault.ok()) {
    ++cyclesSinceReference_;
    return fault;
  }
  reference_ = f.position;
  hasReference_ = true;
  cyclesSinceReference_ = 1;
  return fault;
}

}  // namespace naokick::motion

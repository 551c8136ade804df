#include "naokick/motion/robot_limits.hpp"

#include <algorithm>

namespace naokick::motion {

bool RobotLimits::Debounced::update(LimitLevel seen, int confirmFrames) {
  if (seen != candidate) {
    candidate = seen;
    frames = 0;
  }
  if (candidate == confirmed || ++frames < confirmFrames) return false;
  confirmed = candidate;
  return true;
}

LimitLevel RobotLimits::temperatureLevel(const lola::SensorFrame& f, int& joint,
                                         float& value) const {
  LimitLevel worst = LimitLevel::Ok;
  for (std::size_t i = 0; i < lola::kJointCount; ++i) {
    const double t = f.temperature[i];
    const int status = f.status[i];
    LimitLevel level = LimitLevel::Ok;
    if (t >= config_.temperatureCriticalC || status >= config_.statusCritical) {
      level = LimitLevel::Critical;
    } else if (t >= config_.temperatureWarnC || status >= config_.statusWarn) {
      level = LimitLevel::Warn;
    }
    if (level > worst || (level == worst && level != LimitLevel::Ok && f.temperature[i] > value)) {
      worst = level;
      joint = static_cast<int>(i);
      value = f.temperature[i];
    }
  }
  return worst;
}

LimitLevel RobotLimits::batteryLevel(float charge) const {
  if (charge <= config_.batteryCritical) return LimitLevel::Critical;
  if (charge <= config_.batteryWarn) return LimitLevel::Warn;
  return LimitLevel::Ok;
}

void RobotLimits::observe(const lola::SensorFrame& f) {
  int joint = -1;
  float hottest = 0.0F;
  const LimitLevel before = temperature_.confirmed;
  if (temperature_.update(temperatureLevel(f, joint, hottest), config_.confirmFrames)) {
    const LimitLevel now = temperature_.confirmed;
    if (now != LimitLevel::Ok && before == LimitLevel::Ok) ++counters_.temperatureWarnings;
    if (now == LimitLevel::Critical) ++counters_.temperatureCritical;
    if (now != LimitLevel::Ok) {
      counters_.hottestJoint = joint;
      counters_.hottestC = hottest;
    }
  }
  const LimitLevel batteryBefore = battery_.confirmed;
  if (battery_.update(batteryLevel(f.battery.charge), config_.confirmFrames)) {
    const LimitLevel now = battery_.confirmed;
    if (now != LimitLevel::Ok && batteryBefore == LimitLevel::Ok) ++counters_.batteryWarnings;
    if (now == LimitLevel::Critical) ++counters_.batteryCritical;
    if (now != LimitLevel::Ok)
      counters_.lowestCharge = std::min(counters_.lowestCharge, f.battery.charge);
  }
}

}  // namespace naokick::motion

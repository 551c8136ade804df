#pragma once
// The robot's own limits, from what LoLA reports: joint temperatures and status, the battery's
// charge. Warns at the warning levels and says when a critical one holds, so that the module
// sits down and goes limp rather than burn a motor or drop on an empty battery (motion.yaml
// `robot_limits`, docs/safety.md).

#include <cstdint>

#include "naokick/lola/frames.hpp"
#include "naokick/motion/motion_config.hpp"

namespace naokick::motion {

enum class LimitLevel : std::uint8_t { Ok, Warn, Critical };

struct RobotLimitCounters {
  std::uint64_t temperatureWarnings = 0;  // times a joint became hot (Ok → Warn or worse)
  std::uint64_t batteryWarnings = 0;      // times the battery became low
  std::uint64_t temperatureCritical = 0;  // times a critical temperature held confirm_frames
  std::uint64_t batteryCritical = 0;
  int hottestJoint = -1;  // at the last warning or critical level
  float hottestC = 0.0F;
  float lowestCharge = 1.0F;  // the lowest confirmed charge seen at a warning or worse
};

class RobotLimits {
 public:
  explicit RobotLimits(const RobotLimitsConfig& config) : config_(config) {}

  /// Real-time safe. Judges one (plausible) frame; a level counts once it has held
  /// confirm_frames in a row.
  void observe(const lola::SensorFrame& f);
  LimitLevel temperature() const { return temperature_.confirmed; }
  LimitLevel battery() const { return battery_.confirmed; }
  bool critical() const {
    return temperature_.confirmed == LimitLevel::Critical ||
           battery_.confirmed == LimitLevel::Critical;
  }
  /// The last frame alone was critical, or a critical level holds: nothing starts on it.
  bool criticalNow() const {
    return critical() || temperatureCriticalNow() || batteryCriticalNow();
  }
  bool batteryCriticalNow() const {
    return battery_.candidate == LimitLevel::Critical || battery_.confirmed == LimitLevel::Critical;
  }
  bool temperatureCriticalNow() const {
    return temperature_.candidate == LimitLevel::Critical ||
           temperature_.confirmed == LimitLevel::Critical;
  }
  const RobotLimitCounters& counters() const { return counters_; }

 private:
  /// A level that must hold confirm_frames in a row to replace the confirmed one.
  struct Debounced {
    LimitLevel confirmed = LimitLevel::Ok;
    LimitLevel candidate = LimitLevel::Ok;
    int frames = 0;
    /// True when `seen` has just become the confirmed level.
    bool update(LimitLevel seen, int confirmFrames);
  };
  LimitLevel temperatureLevel(const lola::SensorFrame& f, int& joint, float& value) const;
  LimitLevel batteryLevel(float charge) const;

  RobotLimitsConfig config_;
  Debounced temperature_;
  Debounced battery_;
  RobotLimitCounters counters_;
};

}  // namespace naokick::motion

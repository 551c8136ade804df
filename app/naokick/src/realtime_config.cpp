#include "naokick/app/realtime_config.hpp"

#include <fmt/format.h>

namespace naokick::app {

RealtimeConfig readRealtimeConfig(const config::YamlNode& root) {
  const config::YamlNode rt = root.child("realtime");
  RealtimeConfig c;
  c.motionPriority = rt.integer("motion_priority", 0, 99);
  c.visionPriority = rt.integer("vision_priority", 0, 99);
  if (c.motionPriority > 0 && c.visionPriority >= c.motionPriority) {
    rt.child("vision_priority")
        .fail(fmt::format("{} must be below motion_priority {} (vision must never delay a tick)",
                          c.visionPriority, c.motionPriority));
  }
  c.motionCpu = rt.integer("motion_cpu", -1, 1023);
  c.lockMemory = rt.boolean("lock_memory");
  c.prefaultStackKib = rt.integer("prefault_stack_kib", 0, 8192);
  c.overrunBudgetUs = rt.integer("overrun_budget_us", 50, 12000);
  root.refuseUnread();
  return c;
}

void turnOffRealtime(RealtimeConfig& config) {
  config.motionPriority = 0;
  config.visionPriority = 0;
  config.motionCpu = -1;
  config.lockMemory = false;
  config.prefaultStackKib = 0;
}

}  // namespace naokick::app

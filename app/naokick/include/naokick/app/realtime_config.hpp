#pragma once
// The process's real-time set-up (config/realtime.yaml), done once before the loop.

#include "naokick/config/yaml_reader.hpp"

namespace naokick::app {

struct RealtimeConfig {
  int motionPriority = 40;     // SCHED_FIFO priority of the motion thread; 0: SCHED_OTHER
  int visionPriority = 20;     // SCHED_FIFO of the vision/planning thread, below motion; 0: OTHER
  int motionCpu = -1;          // pin the motion thread to this CPU (vision then avoids it); -1: any
  bool lockMemory = true;      // mlockall(MCL_CURRENT | MCL_FUTURE), no heap trimming
  int prefaultStackKib = 256;  // stack touched once so the loop never faults on it
  int overrunBudgetUs = 1000;  // a tick (frame in → answer encoded) longer than this is an overrun
};

/// Reads realtime.yaml's `realtime:`. Throws config::ConfigError naming the file and key (a
/// vision priority at or above the motion's is refused: vision must never delay a tick).
RealtimeConfig readRealtimeConfig(const config::YamlNode& root);

/// Every real-time step off: SCHED_OTHER, no pinning, no locking, no pre-faulting (--no-realtime).
void turnOffRealtime(RealtimeConfig& config);

}  // namespace naokick::app

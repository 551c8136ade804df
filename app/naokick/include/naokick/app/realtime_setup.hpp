#pragma once
// The process's real-time set-up, done once before the loop: memory locked, stack pre-faulted,
// SCHED_FIFO and CPU affinity for the motion thread, lower for vision. Each step is reported;
// a step the system refuses (no privileges on a laptop, a CPU that does not exist) is a
// warning, and the module runs on without it. Not real-time safe (that is its point).

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "naokick/app/realtime_config.hpp"

namespace naokick::app {

struct RealtimeStep {
  std::string name;    // "lock_memory", "prefault_stack", "motion_priority", ...
  bool ok = false;     // done as configured (a step configured off is ok and says so)
  std::string detail;  // what was done, or why not
};

/// Sets up the calling thread as the motion thread, and the process's memory. Call after the
/// helper threads (logging, vision) are started: a new thread inherits its creator's policy,
/// and they must not run at the motion thread's priority.
std::vector<RealtimeStep> setUpMotionThread(const RealtimeConfig& config);

/// Sets up the calling thread as the vision/planning thread: its own priority (or back to
/// SCHED_OTHER) and, when the motion thread is pinned, every other CPU.
std::vector<RealtimeStep> setUpVisionThread(const RealtimeConfig& config);

/// Logs each step: info when done, a warning when the system refused it.
void logSteps(const std::vector<RealtimeStep>& steps);

/// The steps for a run's report: [{"step", "ok", "detail"}, ...].
nlohmann::json stepsJson(const std::vector<RealtimeStep>& steps);

/// Names the calling thread (15 characters at most; shows in top, ps and pgrep -x).
void nameThread(const char* name);

}  // namespace naokick::app

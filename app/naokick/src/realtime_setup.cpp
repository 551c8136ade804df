#include "naokick/app/realtime_setup.hpp"

#include <alloca.h>
#include <fmt/format.h>
#include <malloc.h>
#include <pthread.h>
#include <sched.h>
#include <spdlog/spdlog.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <cstring>
#include <fstream>

namespace naokick::app {
namespace {

std::string errorText(int err) { return std::strerror(err); }

/// VmLck of this process from /proc/self/status, for the report ("" when unreadable).
std::string lockedMemory() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("VmLck:", 0) == 0) {
      const auto first = line.find_first_not_of(" \t", 6);
      return first == std::string::npos ? "" : line.substr(first);
    }
  }
  return "";
}

RealtimeStep lockMemory(bool on) {
  if (!on) return {"lock_memory", true, "off (config)"};
  // Freed memory stays with the process (no trimming, no mmap'd chunks), so a later
  // allocation outside the loop never gives pages back that must then be faulted in again.
  mallopt(M_TRIM_THRESHOLD, -1);
  mallopt(M_MMAP_MAX, 0);
  // One heap for every thread: glibc reserves 64 MiB of address space for each further thread's
  // arena, which MCL_FUTURE would count as locked. The motion thread allocates nothing, so the
  // one lock is the vision and logging threads' alone.
  mallopt(M_ARENA_MAX, 1);
  if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
    return {"lock_memory", false,
            fmt::format("mlockall refused ({}); pages may be faulted in during a tick; raise "
                        "RLIMIT_MEMLOCK (LimitMEMLOCK=infinity) or run as root",
                        errorText(errno))};
  }
  return {"lock_memory", true,
          fmt::format("mlockall(current | future), {} locked", lockedMemory())};
}

// noinline: the touched frame must be this function's own, below the caller's.
[[gnu::noinline]] RealtimeStep prefaultStack(int kib) {
  if (kib <= 0) return {"prefault_stack", true, "off (config)"};
  const std::size_t bytes = static_cast<std::size_t>(kib) * 1024;
  auto* p = static_cast<volatile unsigned char*>(alloca(bytes));
  const long page = sysconf(_SC_PAGESIZE);
  for (std::size_t i = 0; i < bytes; i += static_cast<std::size_t>(page)) p[i] = 0;
  return {"prefault_stack", true, fmt::format("{} KiB touched", kib)};
}

RealtimeStep setPriority(const char* step, int priority) {
  sched_param param{};
  if (priority <= 0) {
    param.sched_priority = 0;
    const int err = pthread_setschedparam(pthread_self(), SCHED_OTHER, &param);
    if (err != 0) return {step, false, fmt::format("SCHED_OTHER refused ({})", errorText(err))};
    return {step, true, "SCHED_OTHER (config)"};
  }
  param.sched_priority = priority;
  const int err = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
  if (err != 0) {
    return {step, false,
            fmt::format("SCHED_FIFO {} refused ({}); the thread stays SCHED_OTHER; allow it with "
                        "LimitRTPRIO / limits.conf rtprio, or run as root",
                        priority, errorText(err))};
  }
  return {step, true, fmt::format("SCHED_FIFO {}", priority)};
}

RealtimeStep pinMotion(int cpu) {
  if (cpu < 0) return {"motion_cpu", true, "any CPU (config)"};
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(static_cast<unsigned>(cpu), &set);
  const int err = pthread_setaffinity_np(pthread_self(), sizeof(set), &set);
  if (err != 0) {
    return {"motion_cpu", false,
            fmt::format("CPU {} refused ({}); {} CPUs online", cpu, errorText(err),
                        sysconf(_SC_NPROCESSORS_ONLN))};
  }
  return {"motion_cpu", true, fmt::format("pinned to CPU {}", cpu)};
}

RealtimeStep keepVisionOffMotionCpu(int motionCpu) {
  if (motionCpu < 0) return {"vision_cpus", true, "any CPU (motion is not pinned)"};
  cpu_set_t set;
  CPU_ZERO(&set);
  const long online = sysconf(_SC_NPROCESSORS_ONLN);
  for (long c = 0; c < online && c < CPU_SETSIZE; ++c) {
    if (c != motionCpu) CPU_SET(static_cast<unsigned>(c), &set);
  }
  if (CPU_COUNT(&set) == 0) return {"vision_cpus", false, "no CPU left beside the motion thread's"};
  const int err = pthread_setaffinity_np(pthread_self(), sizeof(set), &set);
  if (err != 0) return {"vision_cpus", false, fmt::format("refused ({})", errorText(err))};
  return {"vision_cpus", true,
          fmt::format("every CPU but {} ({} CPUs)", motionCpu, CPU_COUNT(&set))};
}

}  // namespace

std::vector<RealtimeStep> setUpMotionThread(const RealtimeConfig& config) {
  std::vector<RealtimeStep> steps;
  steps.push_back(lockMemory(config.lockMemory));
  steps.push_back(prefaultStack(config.prefaultStackKib));
  steps.push_back(pinMotion(config.motionCpu));
  steps.push_back(setPriority("motion_priority", config.motionPriority));
  return steps;
}

std::vector<RealtimeStep> setUpVisionThread(const RealtimeConfig& config) {
  std::vector<RealtimeStep> steps;
  steps.push_back(keepVisionOffMotionCpu(config.motionCpu));
  steps.push_back(setPriority("vision_priority", config.visionPriority));
  return steps;
}

void logSteps(const std::vector<RealtimeStep>& steps) {
  for (const RealtimeStep& s : steps) {
    if (s.ok) {
      spdlog::info("realtime: {}: {}", s.name, s.detail);
    } else {
      spdlog::warn("realtime: {}: {}", s.name, s.detail);
    }
  }
}

nlohmann::json stepsJson(const std::vector<RealtimeStep>& steps) {
  nlohmann::json j = nlohmann::json::array();
  for (const RealtimeStep& s : steps)
    j.push_back({{"step", s.name}, {"ok", s.ok}, {"detail", s.detail}});
  return j;
}

void nameThread(const char* name) { prctl(PR_SET_NAME, name, 0, 0, 0); }

}  // namespace naokick::app

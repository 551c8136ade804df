#pragma once
// naokick-tool jitter: one run — stress-ng (the load), cyclictest (the floor), fakelola and
// naokick against each other over a Unix socket — with every program's output in one folder.

#include <cstdint>
#include <string>
#include <vector>

#include "naokick/jitter/jitter_load.hpp"

namespace naokick::tool {

struct JitterRunOptions {
  std::uint64_t frames = 10000;
  Load load = Load::None;
  std::string outDir;
  std::string binDir;
  int priority = 40;  // realtime.motion_priority in config/motion.yaml
  int cpu = 0;
  bool cyclictest = true;
  int cyclictestIntervalUs = 1000;
};

struct JitterRun {
  std::string fakelolaReport;    // fakelola.json
  std::string naokickReport;     // naokick.json
  std::string cyclictestResult;  // cyclictest.json, empty without cyclictest
  std::vector<std::string> loadCommand;
  std::vector<std::string> fakelolaCommand;
  std::vector<std::string> naokickCommand;
  std::vector<std::string> cyclictestCommand;
  bool fifoPermitted = false;            // `chrt -f P true` worked
  bool naokickHasRealtimeFlags = false;  // naokick --help lists --realtime-priority and --cpu
  int naokickExit = -1;
  int fakelolaExit = -1;
  int cyclictestExit = -1;
  double durationS = 0.0;         // naokick's start to its exit
  std::string loadAverageBefore;  // /proc/loadavg: what else ran on the machine
  std::string loadAverageAfter;
  std::vector<std::string> warnings;
};

/// Checks the programs, runs, and stops everything it started. Throws UsageError on a missing
/// program or a bad option (exit 2), std::runtime_error when a run goes wrong.
JitterRun runJitter(const JitterRunOptions& options);

/// The first three fields of /proc/loadavg (1, 5, 15 minutes), or "" where there is none.
std::string loadAverage();

/// The CPUs this process may run on (its affinity mask).
std::vector<int> allowedCpus();

}  // namespace naokick::tool

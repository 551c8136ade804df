#pragma once
// naokick-tool jitter: cyclictest (rt-tests) as the floor — how late the OS wakes a SCHED_FIFO
// thread on the same CPU, at the same priority, during the same run — and its JSON result.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "naokick/jitter/jitter_distribution.hpp"

namespace naokick::tool {

struct CyclictestOptions {
  int priority = 0;       // SCHED_FIFO priority; 0: SCHED_OTHER (the system refused FIFO)
  int cpu = 0;            // -a: the CPU the loop runs on
  int intervalUs = 1000;  // -i: 12 samples per LoLA cycle, so its p99.9 rests on enough samples
  int histogramMaxUs = 20000;  // -h: 1 µs bins up to here; beyond counts as overflow
  int durationS = 0;           // -D: a bound only; the tool stops it with SIGINT when the loop ends
  std::string jsonPath;        // --json
};

std::vector<std::string> cyclictestCommand(const CyclictestOptions& o);

/// Thread 0 of cyclictest's --json result: histogram (µs → count), cycles, min, max, avg.
/// Samples not in the histogram (cycles − Σ bins) are its overflow.
LatencyDistribution fromCyclictestJson(const nlohmann::json& result);

}  // namespace naokick::tool

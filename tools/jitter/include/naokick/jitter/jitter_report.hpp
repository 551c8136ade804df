#pragma once
// naokick-tool jitter: jitter.json from the programs' reports, and its text summary.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "naokick/jitter/jitter_distribution.hpp"
#include "naokick/jitter/jitter_run.hpp"

namespace naokick::tool {

struct JitterInputs {
  std::string name;
  std::uint64_t framesRequested = 0;
  Load load = Load::None;
  int priority = 0;
  int cpu = 0;
  int cyclictestIntervalUs = 0;
  double maxMissedFraction = 0.001;
  const JitterRun* run = nullptr;
  nlohmann::json fakelola;                        // fakelola.json
  nlohmann::json naokick;                         // naokick.json (null if missing)
  std::optional<LatencyDistribution> cyclictest;  // thread 0 of cyclictest.json
};

nlohmann::json jitterJson(const JitterInputs& in);
std::string jitterSummary(const nlohmann::json& j);

/// Kernel name, version, whether it is PREEMPT_RT, and the CPUs, for the record.
nlohmann::json machineJson();

}  // namespace naokick::tool

#pragma once
// naokick-tool jitter: jitter.png — the latency distributions on log-log axes (µs, count per
// bin of 1/20 decade), with p50 / p99 / p99.9 marked and the 12 ms deadline.

#include <string>
#include <vector>

#include "naokick/jitter/jitter_distribution.hpp"

namespace naokick::tool {

struct PlotSeries {
  std::string label;
  LatencyDistribution distribution;
};

/// Throws UsageError when the file cannot be written.
void writeJitterPlot(const std::vector<PlotSeries>& series, const std::string& pngPath,
                     const std::string& title, double deadlineUs);

}  // namespace naokick::tool

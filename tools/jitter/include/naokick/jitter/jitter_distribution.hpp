#pragma once
// naokick-tool jitter: a latency distribution as 1 µs bins (fakelola's report histograms,
// cyclictest's histogram), with nearest-rank percentiles read from the bins.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <vector>

namespace naokick::tool {

struct LatencyBin {
  std::int64_t lowerUs = 0;  // samples in [lowerUs, lowerUs + 1)
  std::uint64_t count = 0;
};

struct LatencyDistribution {
  std::vector<LatencyBin> bins;  // ascending
  std::uint64_t overflow = 0;    // samples beyond the last bin the source keeps (cyclictest -h)
  double minUs = 0.0;
  double maxUs = 0.0;
  double meanUs = 0.0;

  std::uint64_t count() const;
  /// Nearest rank over the bins (the bin's lower edge: 1 µs resolution); a rank among the
  /// overflow reads as maxUs. 0 for no samples.
  double percentile(double p) const;
};

/// fakelola's {"bin_us": 1, "bins": [[lower, count], ...]} with min/max/mean from the bins.
LatencyDistribution fromFakelolaHistogram(const nlohmann::json& histogram);

}  // namespace naokick::tool

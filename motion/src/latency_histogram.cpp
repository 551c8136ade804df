#include "naokick/motion/latency_histogram.hpp"

#include <cmath>

namespace naokick::motion {

std::uint64_t LatencyHistogram::percentile(double q) const {
  if (total_ == 0) return 0;
  const auto need = static_cast<std::uint64_t>(std::ceil(q * static_cast<double>(total_)));
  std::uint64_t seen = 0;
  for (std::uint32_t i = 0; i < kBuckets; ++i) {
    seen += counts_[i];
    if (seen >= need && seen > 0) return i == kBuckets - 1 ? max_ : i;
  }
  return max_;
}

}  // namespace naokick::motion

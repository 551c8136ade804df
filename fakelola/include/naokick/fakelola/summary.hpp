#pragma once
// Percentiles of timing samples, for the report.

#include <cstddef>
#include <span>

namespace naokick::fakelola {

struct Summary {
  std::size_t count = 0;
  double p50 = 0.0;
  double p99 = 0.0;
  double max = 0.0;
  double mean = 0.0;
};

/// Nearest-rank percentiles; all zero for no samples. Not real-time safe (copies and sorts).
Summary summarize(std::span<const double> samples);

}  // namespace naokick::fakelola

#include "naokick/jitter/jitter_distribution.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace naokick::tool {

std::uint64_t LatencyDistribution::count() const {
  std::uint64_t n = overflow;
  for (const auto& b : bins) n += b.count;
  return n;
}

double LatencyDistribution::percentile(double p) const {
  const std::uint64_t n = count();
  if (n == 0) return 0.0;
  const auto rank =
      std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::ceil(p * static_cast<double>(n))));
  std::uint64_t seen = 0;
  for (const auto& b : bins) {
    seen += b.count;
    if (seen >= rank) return static_cast<double>(b.lowerUs);
  }
  return maxUs;
}

LatencyDistribution fromFakelolaHistogram(const nlohmann::json& histogram) {
  if (histogram.value("bin_us", 0) != 1)
    throw std::runtime_error("fakelola histogram: expected \"bin_us\": 1");
  LatencyDistribution d;
  double sum = 0.0;
  for (const auto& pair : histogram.at("bins")) {
    LatencyBin b{pair.at(0).get<std::int64_t>(), pair.at(1).get<std::uint64_t>()};
    sum += (static_cast<double>(b.lowerUs) + 0.5) * static_cast<double>(b.count);
    d.bins.push_back(b);
  }
  std::sort(d.bins.begin(), d.bins.end(),
            [](const LatencyBin& a, const LatencyBin& b) { return a.lowerUs < b.lowerUs; });
  if (!d.bins.empty()) {
    d.minUs = static_cast<double>(d.bins.front().lowerUs);
    d.maxUs = static_cast<double>(d.bins.back().lowerUs);
    d.meanUs = sum / static_cast<double>(d.count());
  }
  return d;
}

}  // namespace naokick::tool

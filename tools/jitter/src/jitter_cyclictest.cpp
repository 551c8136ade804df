#include "naokick/jitter/jitter_cyclictest.hpp"

#include <algorithm>
#include <stdexcept>

namespace naokick::tool {

std::vector<std::string> cyclictestCommand(const CyclictestOptions& o) {
  return {"cyclictest",
          "-m",  // mlockall, as naokick does: no page fault in the measured path
          "-q",  // only the summary at the end
          "-p",
          std::to_string(o.priority),
          "-a",
          std::to_string(o.cpu),
          "-t",
          "1",
          "-i",
          std::to_string(o.intervalUs),
          "-h",
          std::to_string(o.histogramMaxUs),
          "-D",
          std::to_string(std::max(1, o.durationS)),
          "--json=" + o.jsonPath};
}

LatencyDistribution fromCyclictestJson(const nlohmann::json& result) {
  const auto& threads = result.at("thread");
  if (!threads.contains("0")) throw std::runtime_error("cyclictest JSON: no thread 0");
  const auto& t = threads.at("0");
  LatencyDistribution d;
  std::uint64_t inBins = 0;
  for (const auto& [key, count] : t.at("histogram").items()) {
    const LatencyBin b{std::stoll(key), count.get<std::uint64_t>()};
    inBins += b.count;
    d.bins.push_back(b);
  }
  std::sort(d.bins.begin(), d.bins.end(),
            [](const LatencyBin& a, const LatencyBin& b) { return a.lowerUs < b.lowerUs; });
  const auto cycles = t.at("cycles").get<std::uint64_t>();
  d.overflow = cycles > inBins ? cycles - inBins : 0;
  d.minUs = t.at("min").get<double>();
  d.maxUs = t.at("max").get<double>();
  d.meanUs = t.at("avg").get<double>();
  return d;
}

}  // namespace naokick::tool

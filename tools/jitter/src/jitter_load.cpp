#include "naokick/jitter/jitter_load.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "naokick/tool/number_list.hpp"

namespace naokick::tool {

Load parseLoad(const std::string& text) {
  if (text == "none") return Load::None;
  if (text == "other-core") return Load::OtherCore;
  if (text == "all") return Load::All;
  throw UsageError(fmt::format("--load: none, other-core or all, not '{}'", text));
}

std::string_view loadName(Load load) {
  switch (load) {
    case Load::None:
      return "none";
    case Load::OtherCore:
      return "other-core";
    case Load::All:
      return "all";
  }
  return "?";
}

std::vector<std::string> stressCommand(Load load, int rtCpu, const std::vector<int>& cpus,
                                       int timeoutS) {
  if (load == Load::None) return {};
  std::vector<int> loaded;
  for (const int c : cpus)
    if (load == Load::All || c != rtCpu) loaded.push_back(c);
  if (loaded.empty())
    throw UsageError(fmt::format("--load other-core: no CPU besides {} to load", rtCpu));
  // Per loaded CPU one CPU-bound worker (matrix/FFT mix, keeps the core busy) and one memory
  // worker (128 MB of page-touching: evicts the shared caches, loads the memory bus).
  const std::string n = std::to_string(loaded.size());
  return {"stress-ng",
          "--cpu",
          n,
          "--vm",
          n,
          "--vm-bytes",
          "128M",
          "--taskset",
          fmt::format("{}", fmt::join(loaded, ",")),
          "--timeout",
          fmt::format("{}s", timeoutS),
          "--metrics-brief"};
}

}  // namespace naokick::tool

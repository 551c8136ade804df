#include "number_list.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>

namespace naokick::tool {

std::vector<double> parseNumberList(const std::string& text, std::size_t count,
                                    const std::string& what) {
  std::vector<double> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    std::string item =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const auto first = item.find_first_not_of(" \t");
    const auto last = item.find_last_not_of(" \t");
    item = first == std::string::npos ? "" : item.substr(first, last - first + 1);
    double v = 0.0;
    const char* end = item.data() + item.size();
    const auto [ptr, ec] = std::from_chars(item.data(), end, v);
    if (item.empty() || ec != std::errc() || ptr != end || !std::isfinite(v)) {
      throw UsageError(fmt::format("{}: item {} '{}' is not a number", what, out.size() + 1, item));
    }
    out.push_back(v);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (out.size() != count) {
    throw UsageError(
        fmt::format("{}: expected {} comma-separated numbers, got {}", what, count, out.size()));
  }
  return out;
}

}  // namespace naokick::tool

#include "naokick/config/number_list.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <system_error>

namespace naokick::config {
namespace {

std::string_view trimmed(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

/// Item `index` (1-based) of the list named `what`, as a finite number.
double parseItem(std::string_view item, std::size_t index, std::string_view what) {
  if (item.empty()) throw NumberListError(fmt::format("{}: item {} is empty", what, index));
  std::string_view digits = item;
  if (digits.size() > 1 && digits[0] == '+' && digits[1] != '-' && digits[1] != '+')
    digits.remove_prefix(1);  // from_chars takes no '+'
  double v = 0.0;
  const char* end = digits.data() + digits.size();
  const auto [ptr, ec] = std::from_chars(digits.data(), end, v);
  if (ec == std::errc::result_out_of_range && ptr == end) {
    throw NumberListError(
        fmt::format("{}: item {} '{}' is out of the range of a double", what, index, item));
  }
  if (ec != std::errc() || ptr != end) {
    throw NumberListError(fmt::format("{}: item {} '{}' is not a number", what, index, item));
  }
  if (!std::isfinite(v)) {
    throw NumberListError(fmt::format("{}: item {} '{}' is not finite", what, index, item));
  }
  return v;
}

}  // namespace

std::vector<double> parseNumberList(std::string_view text, std::size_t count,
                                    std::string_view what) {
  std::vector<double> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string_view item =
        trimmed(text.substr(start, comma == std::string_view::npos ? text.npos : comma - start));
    out.push_back(parseItem(item, out.size() + 1, what));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  if (out.size() != count) {
    throw NumberListError(
        fmt::format("{}: expected {} comma-separated numbers, got {}", what, count, out.size()));
  }
  return out;
}

}  // namespace naokick::config

#include "naokick/tool/cli_checks.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>

namespace naokick::tool {

CLI::Validator finiteIn(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || end != text.c_str() + text.size()) {
          return fmt::format("'{}' is not a number", text);
        }
        if (!std::isfinite(v)) return fmt::format("'{}' is not finite", text);
        if (v < lo || v > hi) return fmt::format("{} is outside [{}, {}]", text, lo, hi);
        return std::string();
      },
      fmt::format("NUMBER in [{}, {}]", lo, hi));
}

CLI::Validator wholeNonNegative() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const bool digits =
            !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
        return digits ? std::string() : fmt::format("'{}' is not a whole number ≥ 0", text);
      },
      "UINT");
}

}  // namespace naokick::tool

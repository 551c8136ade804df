#pragma once
// CLI11 validators for the tool's numeric options. CLI11's own Range and NonNegativeNumber let a
// NaN through (every comparison with it is false) and check no more than the sign.

#include <CLI/CLI.hpp>
#include <string>

namespace naokick::tool {

/// A finite number lo ≤ v ≤ hi ("nan", "inf" and 1e300 refused), named in the error.
CLI::Validator finiteIn(double lo, double hi);

/// Digits only: a whole number ≥ 0 for an unsigned option, where "-1" would wrap to 2^64 − 1.
CLI::Validator wholeNonNegative();

}  // namespace naokick::tool

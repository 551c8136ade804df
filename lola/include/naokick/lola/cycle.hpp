#pragma once
// LoLA's clock: one sensor frame every 12 ms (83 Hz). The one definition of the cycle.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>

namespace naokick::lola {

inline constexpr std::chrono::milliseconds kCycle{12};
inline constexpr double kCycleS = 0.012;

/// The whole cycles nearest to `seconds`, at least one (a planned phase's length in ticks).
inline std::size_t cyclesIn(double seconds) {
  return static_cast<std::size_t>(std::max(1.0, std::round(seconds / kCycleS)));
}

}  // namespace naokick::lola

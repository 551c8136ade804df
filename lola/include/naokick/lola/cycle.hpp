#pragma once
// LoLA's clock: one sensor frame every 12 ms (83 Hz). The one definition of the cycle.

#include <chrono>

namespace naokick::lola {

inline constexpr std::chrono::milliseconds kCycle{12};
inline constexpr double kCycleS = 0.012;

}  // namespace naokick::lola

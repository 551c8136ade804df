#pragma once
// LoLA's clock: one sensor frame every 12 ms (83 Hz).

#include <chrono>

namespace naokick::fakelola {

using Clock = std::chrono::steady_clock;

inline constexpr std::chrono::milliseconds kCycle{12};
inline constexpr double kCycleSeconds = 0.012;

}  // namespace naokick::fakelola

#pragma once
// fakelola's clock: the steady clock, and LoLA's cycle from lola/cycle.hpp (one definition).

#include <chrono>

#include "naokick/lola/cycle.hpp"

namespace naokick::fakelola {

using Clock = std::chrono::steady_clock;
using lola::kCycle;
using lola::kCycleS;

}  // namespace naokick::fakelola

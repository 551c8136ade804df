#pragma once
// Left or right, and which sole carries the robot: one of them, or both.

#include <cstddef>
#include <cstdint>

namespace naokick::model {

enum class Side : std::uint8_t { Left, Right };

/// +1 for the left side, −1 for the right: the sign of y for mirrored offsets.
constexpr double sideSign(Side s) { return s == Side::Left ? 1.0 : -1.0; }

/// 0 for the left side, 1 for the right: the index of a per-side array, left first.
constexpr std::size_t sideIndex(Side s) { return s == Side::Left ? 0 : 1; }
constexpr Side otherSide(Side s) { return s == Side::Left ? Side::Right : Side::Left; }
constexpr const char* sideName(Side s) { return s == Side::Left ? "left" : "right"; }

/// Which sole carries the robot during a pose: the balance acts only on single support.
enum class Support : std::uint8_t { Both, Left, Right };

/// Single support on the sole of `s`.
constexpr Support supportOn(Side s) { return s == Side::Left ? Support::Left : Support::Right; }

}  // namespace naokick::model

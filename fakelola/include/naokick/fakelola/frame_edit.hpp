#pragma once
// Edits of an encoded sensor frame's msgpack bytes, for fault injection: a value put into one
// float, a key taken out, every float32 widened to float64. They work on the bytes, not on a
// SensorFrame, because the faults are exactly what lola::encodeSensor never writes. Only the
// msgpack a sensor frame holds is understood (maps, arrays, strings, floats, small ints,
// bools, nil). Real-time safe: no allocation.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

namespace naokick::fakelola {

/// Writes `value` (as float32) over element `index` of the top-level key `key`'s array, in
/// place. False when the key, the element or a float32 there is not found.
bool setFloatElement(std::span<char> frame, std::string_view key, std::uint32_t index, float value);

/// Copies `frame` into `out` without the top-level key `key` (the map one entry shorter).
/// The bytes written, or 0 when the key is not there or `out` is too small.
std::size_t copyWithoutKey(std::span<const char> frame, std::string_view key, std::span<char> out);

/// Copies `frame` into `out` with every float32 (0xca) written as float64 (0xcb) of the same
/// value. The bytes written, or 0 when `frame` is not understood or `out` is too small.
std::size_t copyWidened(std::span<const char> frame, std::span<char> out);

}  // namespace naokick::fakelola

#pragma once
// What every fuzz target does when an invariant breaks: say which, and abort so that libFuzzer
// saves the input as a crash. Not a test framework: one line is enough to start debugging.

#include <array>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <span>
#include <type_traits>

namespace naokick::fuzz {

[[noreturn]] inline void fail(const char* what) {
  std::fprintf(stderr, "fuzz invariant broken: %s\n", what);
  std::fflush(stderr);
  std::abort();
}

inline void check(bool ok, const char* what) {
  if (!ok) fail(what);
}

/// Bit-for-bit equality of two values of a trivially copyable type (-0.0 differs from 0.0).
template <typename T>
bool sameBits(const T& a, const T& b) {
  static_assert(std::is_trivially_copyable_v<T>);
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

/// The input as libFuzzer hands it over, as the span the decoders take.
inline std::span<const char> asChars(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

}  // namespace naokick::fuzz

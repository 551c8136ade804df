#include "naokick/lola/frames.hpp"

#include <algorithm>

namespace naokick::lola {

bool FixedString::assign(std::string_view s) {
  const std::size_t n = std::min(s.size(), kCapacity);
  std::copy_n(s.data(), n, chars.data());
  std::fill(chars.begin() + static_cast<std::ptrdiff_t>(n), chars.end(), '\0');
  length = static_cast<std::uint8_t>(n);
  return n == s.size();
}

}  // namespace naokick::lola

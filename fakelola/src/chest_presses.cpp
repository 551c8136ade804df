#include "naokick/fakelola/chest_presses.hpp"

#include <algorithm>

namespace naokick::fakelola {

ChestPresses::ChestPresses(std::vector<std::uint64_t> startFrames)
    : starts_(std::move(startFrames)) {
  std::sort(starts_.begin(), starts_.end());
}

float ChestPresses::value(std::uint64_t frame) const {
  // The last press starting at or before `frame`; presses are few, a linear scan would do too.
  auto it = std::upper_bound(starts_.begin(), starts_.end(), frame);
  if (it == starts_.begin()) return 0.0F;
  --it;
  return frame - *it < kChestPressFrames ? 1.0F : 0.0F;
}

}  // namespace naokick::fakelola

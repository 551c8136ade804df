#pragma once
// Scheduled presses of the chest button, by frame number (frames sent since the first client
// connected, counting on across reconnects). A press lasts 10 frames (120 ms).

#include <cstdint>
#include <vector>

namespace naokick::fakelola {

inline constexpr std::uint64_t kChestPressFrames = 10;

class ChestPresses {
 public:
  explicit ChestPresses(std::vector<std::uint64_t> startFrames = {});
  /// 1.0 while frame `frame` lies in [start, start + 10) for any start, else 0.0.
  float value(std::uint64_t frame) const;

 private:
  std::vector<std::uint64_t> starts_;  // sorted
};

}  // namespace naokick::fakelola

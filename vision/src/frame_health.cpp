#include "naokick/vision/frame_health.hpp"

#include <bit>
#include <cstring>

namespace naokick::vision {

namespace {

constexpr std::uint64_t kMultiplier = 0x9E3779B97F4A7C15ULL;  // 2⁶⁴ / golden ratio, odd

/// One word into the running hash: the rotation brings the high bits, which the multiply mixes
/// best, back down to the low ones; the chain makes the hash depend on the word's position.
std::uint64_t step(std::uint64_t h, std::uint64_t word) {
  return (std::rotl(h, 23) ^ word) * kMultiplier;
}

/// MurmurHash3's finaliser: every input bit reaches every output bit.
std::uint64_t finalise(std::uint64_t h) {
  h ^= h >> 33;
  h *= 0xFF51AFD7ED558CCDULL;
  h ^= h >> 33;
  h *= 0xC4CEB9FE1A85EC53ULL;
  h ^= h >> 33;
  return h;
}

}  // namespace

std::uint64_t contentHash(const cv::Mat& m) {
  std::uint64_t h =
      step(step(step(0, static_cast<std::uint64_t>(m.rows)), static_cast<std::uint64_t>(m.cols)),
           static_cast<std::uint64_t>(m.type()));
  const std::size_t rowBytes = static_cast<std::size_t>(m.cols) * m.elemSize();
  for (int r = 0; r < m.rows; ++r) {
    const unsigned char* p = m.ptr<unsigned char>(r);
    std::size_t i = 0;
    for (; i + 8 <= rowBytes; i += 8) {
      std::uint64_t w;
      std::memcpy(&w, p + i, 8);
      h = step(h, w);
    }
    if (i < rowBytes) {
      std::uint64_t w = 0;
      std::memcpy(&w, p + i, rowBytes - i);
      h = step(h, w ^ (static_cast<std::uint64_t>(rowBytes - i) << 56));
    }
  }
  return finalise(h);
}

FrameHealth::FrameHealth(FrameHealthSettings settings) : settings_(settings) {}

void FrameHealth::reset(Clock::time_point now) {
  lastFrame_ = now;
  lastHash_ = 0;
  identicalRun_ = 0;
}

void FrameHealth::onFrame(const cv::Mat& frame, Clock::time_point now) {
  const std::uint64_t h = contentHash(frame);
  identicalRun_ = (identicalRun_ > 0 && h == lastHash_) ? identicalRun_ + 1 : 1;
  lastHash_ = h;
  lastFrame_ = now;
}

}  // namespace naokick::vision

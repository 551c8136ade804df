#pragma once
// Is the camera still delivering? Two faults, both seen on V4L2 drivers: a stall (no frame at
// all) and a freeze (frames keep coming but the driver repeats one buffer). A real sensor always
// has noise, so two frames with exactly the same bytes mean a repeated buffer, not a still scene.
// Time is passed in, so tests step it without sleeping. No allocation.

#include <chrono>
#include <cstdint>
#include <opencv2/core.hpp>

namespace naokick::vision {

/// A 64-bit hash of the matrix's size, type and every byte (8 bytes per step, ~0.1 ms for a
/// 640×480 YUYV frame). Equal content gives equal hashes; different content a different one but
/// for a 2⁻⁶⁴ chance.
std::uint64_t contentHash(const cv::Mat& m);

struct FrameHealthSettings {
  /// Stalled: no new frame for this long since the last one (or since reset, i.e. the open).
  std::chrono::steady_clock::duration stallTimeout = std::chrono::seconds(1);
  /// Frozen: this many consecutive frames with identical content (1 s at 30 fps).
  int frozenFrames = 30;
};

class FrameHealth {
 public:
  using Clock = std::chrono::steady_clock;

  explicit FrameHealth(FrameHealthSettings settings = {});

  /// Starts over at `now` (the source was just opened): not stalled, no frame seen.
  void reset(Clock::time_point now);
  /// A new frame arrived at `now`.
  void onFrame(const cv::Mat& frame, Clock::time_point now);

  /// No frame for stallTimeout or longer.
  bool stalled(Clock::time_point now) const { return now - lastFrame_ >= settings_.stallTimeout; }
  /// The last frozenFrames frames (or more) had identical content.
  bool frozen() const { return identicalRun_ >= settings_.frozenFrames; }
  /// How many consecutive frames, the last one included, had the last frame's content (0 before
  /// the first frame).
  int identicalRun() const { return identicalRun_; }
  Clock::duration sinceLastFrame(Clock::time_point now) const { return now - lastFrame_; }
  const FrameHealthSettings& settings() const { return settings_; }

 private:
  FrameHealthSettings settings_;
  Clock::time_point lastFrame_{};
  std::uint64_t lastHash_ = 0;
  int identicalRun_ = 0;
};

}  // namespace naokick::vision

#pragma once
// LoLA's command latency: a reply reaches the motors a few frames late (≈ 3 frames, 36 ms,
// HULKs/hulk#38), so the reply to frame n first shows in frame n + delay. One delay line for
// every body fakelola has (the echo body and the physics body), sized once.

#include <array>
#include <cstddef>
#include <cstdint>

#include "naokick/fakelola/joint_command.hpp"
#include "naokick/lola/frames.hpp"

namespace naokick::fakelola {

/// The delay the echo body uses and physics.yaml's default.
inline constexpr std::size_t kCommandDelayFrames = 3;
/// The longest delay the line holds (physics.yaml's command_delay_frames is checked against it).
inline constexpr std::size_t kMaxCommandDelayFrames = 10;

class CommandDelay {
 public:
  /// The reply to frame n drives frame n + frames; `frames` 0 acts as 1, since a reply cannot
  /// reach the frame it answers. Throws std::invalid_argument above kMaxCommandDelayFrames.
  CommandDelay(std::size_t frames, const JointCommand& initial);

  /// A valid reply arrived: merged into the newest command.
  void command(const lola::ActuatorFrame& reply, std::uint16_t keyMask) {
    latest_.merge(reply, keyMask);
  }
  /// Advances one frame; call once before producing each sensor frame. Returns the command
  /// that is effective for this frame: the newest as it stood `frames` steps ago.
  const JointCommand& step();

  const JointCommand& effective() const { return frames_ == 0 ? latest_ : line_[oldest_]; }
  /// The newest command, not yet delayed.
  const JointCommand& latest() const { return latest_; }

 private:
  std::size_t frames_;
  JointCommand latest_;
  // line_[0, frames_) holds the command as it stood at each of the last `frames_` steps;
  // line_[oldest_] is the one written frames_ − 1 steps ago.
  std::array<JointCommand, kMaxCommandDelayFrames> line_{};
  std::size_t oldest_ = 0;
};

}  // namespace naokick::fakelola

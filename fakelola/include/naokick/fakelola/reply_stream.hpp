#pragma once
// Turns the client's byte stream into judged actuator frames: collects short reads, hands out
// every complete frame in order, and throws away bytes that are not msgpack (one Malformed
// reply per such lump, since where it ends is unknown).

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "naokick/fakelola/reply_outcome.hpp"
#include "naokick/lola/decode.hpp"
#include "naokick/lola/frames.hpp"
#include "naokick/model/joint_limits.hpp"

namespace naokick::fakelola {

struct Reply {
  ReplyOutcome outcome = ReplyOutcome::Malformed;
  std::uint16_t keyMask = 0;    // the keys present; meaningful when outcome is Valid
  std::span<const char> bytes;  // the frame as received; valid until the next writable()
  lola::DecodeResult decode;    // for messages
};

class ReplyStream {
 public:
  explicit ReplyStream(const model::JointLimits& limits) : limits_(limits) {}

  /// Where the next read may put bytes. Never empty.
  std::span<char> writable();
  /// `n` bytes were read into writable().
  void commit(std::size_t n) { end_ += n; }
  /// The next complete reply, or false when the buffer holds no complete frame. Allocation-free.
  /// When the reply is Valid, frame() holds its contents (absent keys zero).
  bool next(Reply& out);
  const lola::ActuatorFrame& frame() const { return frame_; }
  std::size_t buffered() const { return end_ - begin_; }
  void clear() { begin_ = end_ = 0; }

 private:
  model::JointLimits limits_;
  lola::FrameDecoder decoder_;
  lola::ActuatorFrame frame_;
  std::array<char, 4 * lola::kMaxFrameBytes> buffer_{};
  std::size_t begin_ = 0;
  std::size_t end_ = 0;
};

}  // namespace naokick::fakelola

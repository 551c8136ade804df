#pragma once
// The faults of one run, by frame: what becomes of each frame about to be sent (edited,
// dropped, held for a burst, cut in half) and which server behaviours (stall, stop reading)
// start before it. Counts what fired, for the report. Pure: the Server does the sending.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "naokick/fakelola/fault_spec.hpp"
#include "naokick/lola/frames.hpp"

namespace naokick::fakelola {

enum class FrameFate : std::uint8_t {
  Send,               // `bytes` go out
  Drop,               // nothing goes out this cycle
  Hold,               // kept for a burst: nothing goes out yet
  SendHeld,           // the burst's last frame: `bytes` are all its frames, back to back
  SendHalfThenClose,  // `bytes` are the first half of the frame; then the connection is closed
};

struct FrameOut {
  FrameFate fate = FrameFate::Send;
  std::span<const char> bytes;
};

class FaultPlan {
 public:
  static constexpr std::size_t kMaxBurst = 16;

  FaultPlan() = default;
  explicit FaultPlan(std::vector<Fault> faults);

  bool empty() const { return faults_.empty(); }
  /// The stall or stop_reading that starts before frame `n` is made, or nullptr; each fires once.
  const Fault* behaviourBefore(std::uint64_t n);
  /// Real-time safe. Frame `n`'s fate and bytes after the frame faults. The bytes stay valid
  /// until the next call.
  FrameOut apply(std::uint64_t n, std::span<const char> frame);
  /// With SendHeld: the sizes of the burst's frames, in order (for the frame log).
  std::span<const std::size_t> heldSizes() const { return {heldSizes_.data(), heldCount_}; }

  /// The faults that acted, in the order given.
  std::vector<FaultRecord> fired() const;

 private:
  std::span<const char> edit(std::uint64_t n, std::span<const char> frame);
  FrameOut hold(const Fault& burst, std::uint64_t n, std::span<const char> frame);
  void touched(std::size_t i, std::uint64_t n);

  std::vector<Fault> faults_;
  std::vector<FaultRecord> records_;  // one per fault; frames 0 and not started: not fired
  std::vector<bool> started_;
  std::array<char, lola::kMaxFrameBytes> work_{};
  std::array<char, lola::kMaxFrameBytes> spare_{};
  std::array<char, kMaxBurst * lola::kMaxFrameBytes> held_{};
  std::array<std::size_t, kMaxBurst> heldSizes_{};
  std::size_t heldCount_ = 0;
  std::size_t heldBytes_ = 0;
};

}  // namespace naokick::fakelola

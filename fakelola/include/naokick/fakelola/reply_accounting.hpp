#pragma once
// Bookkeeping of the client's replies against the frames sent. Replies carry no frame number,
// so (as on LoLA) a reply belongs to the frame sent last. The first complete reply to a frame
// gives its latency; further replies in the same cycle are "extra". A frame whose cycle ends
// (the next frame is due) without any reply is a missed cycle. Pure: times are passed in.

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "naokick/fakelola/clock.hpp"
#include "naokick/fakelola/reply_outcome.hpp"

namespace naokick::fakelola {

struct ReplyCounts {
  std::uint64_t framesSent = 0;
  std::uint64_t repliesValid = 0;  // first replies to a frame that were valid
  std::uint64_t missedCycles = 0;
  std::uint64_t extraReplies = 0;  // replies beyond the first in one cycle (or before any frame)
  std::array<std::uint64_t, kReplyOutcomeCount> byOutcome{};  // every reply, first or extra

  std::uint64_t invalid(ReplyOutcome o) const { return byOutcome[static_cast<std::size_t>(o)]; }
};

enum class ReplyRole : std::uint8_t { First, Extra };

class ReplyAccounting {
 public:
  /// Reserves room for this many latency and jitter samples (more still work, but allocate).
  explicit ReplyAccounting(std::size_t reserveFrames = 1U << 17);

  /// A frame due at `deadline` went out at `sentAt`. Closes the previous frame's cycle first if
  /// cycleEnded() was not called for it.
  void frameSent(Clock::time_point deadline, Clock::time_point sentAt);
  /// A complete reply arrived at `at`, judged `outcome`.
  ReplyRole replyArrived(Clock::time_point at, ReplyOutcome outcome);
  /// The next frame is due: the current frame's cycle is over (missed if it had no reply).
  void cycleEnded();
  /// Stop or disconnect at `now` while a cycle is open: missed only if `now` is at or past the
  /// cycle's end (`nextDeadline`), otherwise the frame just had no time to be answered.
  void abandon(Clock::time_point now, Clock::time_point nextDeadline);

  const ReplyCounts& counts() const { return counts_; }
  /// Reply latency of each answered frame (µs), in order.
  const std::vector<double>& latenciesUs() const { return latenciesUs_; }
  /// Lateness of each send against its absolute deadline (µs), in order.
  const std::vector<double>& sendJitterUs() const { return jitterUs_; }

 private:
  ReplyCounts counts_;
  std::vector<double> latenciesUs_;
  std::vector<double> jitterUs_;
  Clock::time_point sentAt_{};
  bool open_ = false;      // a frame has been sent and its cycle is not over
  bool answered_ = false;  // the open frame has had its first reply
};

}  // namespace naokick::fakelola

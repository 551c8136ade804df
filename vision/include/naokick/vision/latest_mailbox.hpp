#pragma once
// The newest value from one thread to one other, e.g. the vision thread's latest ball estimate to
// the motion tick: the producer never waits for the consumer, the consumer never waits for the
// producer, and a value the consumer has not taken yet is simply replaced by a newer one.
//
// A triple buffer: three slots, of which the producer owns one (back), the consumer owns one
// (front), and the third (middle) is in passing. One atomic byte holds the middle's index and a
// "fresh" bit. publish() writes its back slot and swaps it with the middle, setting fresh; take()
// swaps its front slot with the middle, clearing fresh, and reads the slot it got. Each side only
// ever touches the slot it owns, so the copy of T needs no lock and no retry.
//
// Memory orders. Both swaps are one exchange with acq_rel:
//  - publish's release makes the bytes just written to the slot visible to the take that acquires
//    its index; take's acquire is what makes them visible there.
//  - take's release orders its reads of its old front slot before handing that slot back to the
//    producer; publish's acquire makes sure the producer's next writes into it come after them.
// take() first looks at the fresh bit with a relaxed load: only the consumer clears the bit, so a
// set bit seen there is still set at the exchange, which does the acquiring; a bit not seen yet
// is seen by a later take.
//
// Lock-free (one atomic exchange per call and no loop; on x86, the NAO v6's Atom, a single
// xchg), allocation-free and noexcept on both sides. Exactly one producer and one consumer thread.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace naokick::vision {

template <typename T>
class LatestMailbox {
  static_assert(std::is_trivially_copyable_v<T>, "LatestMailbox copies T as plain bytes");
  static_assert(std::is_default_constructible_v<T>, "LatestMailbox's slots start as T{}");
  static_assert(std::atomic<std::uint8_t>::is_always_lock_free,
                "LatestMailbox needs a lock-free atomic byte");

 public:
  LatestMailbox() = default;
  LatestMailbox(const LatestMailbox&) = delete;
  LatestMailbox& operator=(const LatestMailbox&) = delete;

  /// Producer thread only. Never blocks; replaces a value not taken yet.
  void publish(const T& value) noexcept {
    slots_[back_].value = value;
    const std::uint8_t old =
        state_.exchange(static_cast<std::uint8_t>(back_ | kFresh), std::memory_order_acq_rel);
    back_ = old & kIndexMask;
  }

  /// Consumer thread only. The newest value if one was published since the last take; false
  /// (and `out` untouched) otherwise. Never blocks.
  bool take(T& out) noexcept {
    if ((state_.load(std::memory_order_relaxed) & kFresh) == 0) return false;
    const std::uint8_t old = state_.exchange(front_, std::memory_order_acq_rel);
    front_ = old & kIndexMask;
    out = slots_[front_].value;
    return true;
  }

 private:
  static constexpr std::uint8_t kIndexMask = 0x3;
  static constexpr std::uint8_t kFresh = 0x4;
  // Separate cache lines for the slots and each side's index: the two threads write them.
  static constexpr std::size_t kLine = std::max<std::size_t>(64, alignof(T));

  struct alignas(kLine) Slot {
    T value{};
  };

  Slot slots_[3];
  alignas(kLine) std::atomic<std::uint8_t> state_{1};  // the middle is slot 1, nothing fresh
  alignas(kLine) std::uint8_t back_ = 0;               // the producer's slot
  alignas(kLine) std::uint8_t front_ = 2;              // the consumer's slot
};

}  // namespace naokick::vision

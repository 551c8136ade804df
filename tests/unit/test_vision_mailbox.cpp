// LatestMailbox: the single-thread semantics (empty, newest wins, each value taken once) and a
// two-thread stress run in which every value taken must be whole (no torn copy) and the sequence
// must never go backwards.
#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <thread>

#include "naokick/vision/latest_mailbox.hpp"

namespace nv = naokick::vision;

namespace {

/// A value whose parts all derive from `sequence`, so a copy torn between two publishes shows.
struct Sample {
  std::uint64_t sequence = 0;
  std::array<std::uint64_t, 6> payload{};
  std::uint64_t checksum = 0;

  static Sample make(std::uint64_t sequence) {
    Sample s;
    s.sequence = sequence;
    for (std::size_t i = 0; i < s.payload.size(); ++i) {
      s.payload[i] = (sequence + 1) * 0x9E3779B97F4A7C15ULL ^ (i * 0x0123456789ABCDEFULL);
    }
    s.checksum = s.sum();
    return s;
  }
  std::uint64_t sum() const {
    std::uint64_t h = sequence;
    for (const std::uint64_t p : payload) h = h * 31 + p;
    return h;
  }
  bool whole() const { return checksum == sum(); }
};

TEST(LatestMailbox, EmptyGivesNothing) {
  nv::LatestMailbox<int> box;
  int out = 42;
  EXPECT_FALSE(box.take(out));
  EXPECT_EQ(out, 42) << "untouched";
}

TEST(LatestMailbox, PublishThenTakeOnce) {
  nv::LatestMailbox<int> box;
  box.publish(7);
  int out = 0;
  EXPECT_TRUE(box.take(out));
  EXPECT_EQ(out, 7);
  out = 0;
  EXPECT_FALSE(box.take(out)) << "a value is taken once";
  EXPECT_EQ(out, 0);
}

TEST(LatestMailbox, OverwriteKeepsTheNewest) {
  nv::LatestMailbox<Sample> box;
  for (std::uint64_t i = 1; i <= 5; ++i) box.publish(Sample::make(i));
  Sample out;
  ASSERT_TRUE(box.take(out));
  EXPECT_EQ(out.sequence, 5u);
  EXPECT_TRUE(out.whole());
  EXPECT_FALSE(box.take(out));

  // Alternating, and again after many rounds of the three slots going round.
  for (std::uint64_t i = 6; i < 100; ++i) {
    box.publish(Sample::make(i));
    if (i % 3 == 0) box.publish(Sample::make(++i));
    ASSERT_TRUE(box.take(out)) << i;
    EXPECT_EQ(out.sequence, i);
    EXPECT_TRUE(out.whole());
    EXPECT_FALSE(box.take(out));
  }
}

TEST(LatestMailbox, TwoThreadsNeverTornNeverBackwards) {
  constexpr std::uint64_t kCount = 1'000'000;
  nv::LatestMailbox<Sample> box;

  // Both sides start together, so the takes overlap the publishes (as far as the machine's
  // cores allow: on one free core the run still passes, it just proves less).
  std::atomic<bool> consumerReady{false};
  std::thread producer([&box, &consumerReady] {
    while (!consumerReady.load(std::memory_order_acquire)) {
    }
    for (std::uint64_t i = 1; i <= kCount; ++i) {
      box.publish(Sample::make(i));
      // Now and then let a consumer that shares this core run in the middle of the stream.
      if (i % 4096 == 0) std::this_thread::yield();
    }
  });
  consumerReady.store(true, std::memory_order_release);

  std::uint64_t last = 0;
  std::uint64_t taken = 0;
  std::uint64_t torn = 0;
  std::uint64_t backwards = 0;
  Sample s;
  while (last < kCount) {
    if (!box.take(s)) continue;
    ++taken;
    if (!s.whole()) ++torn;
    if (s.sequence <= last) ++backwards;  // taken twice or older than before
    last = s.sequence;
  }
  producer.join();

  EXPECT_EQ(torn, 0u);
  EXPECT_EQ(backwards, 0u);
  EXPECT_EQ(last, kCount) << "the last value published is always taken";
  EXPECT_GT(taken, 1u);
  Sample after;
  EXPECT_FALSE(box.take(after));
  std::printf("mailbox stress: %llu of %llu values taken\n", static_cast<unsigned long long>(taken),
              static_cast<unsigned long long>(kCount));
}

}  // namespace

#pragma once
// A fixed-size histogram of durations in microseconds: recording is real-time safe (no
// allocation), percentiles are read afterwards.

#include <array>
#include <cstdint>

namespace naokick::motion {

class LatencyHistogram {
 public:
  static constexpr std::uint32_t kBuckets = 100'000;  // 1 µs buckets up to 100 ms; beyond: last

  /// Real-time safe.
  void record(std::uint64_t micros) {
    ++counts_[micros < kBuckets ? micros : kBuckets - 1];
    ++total_;
    if (micros > max_) max_ = micros;
    sum_ += micros;
  }
  std::uint64_t count() const { return total_; }
  std::uint64_t max() const { return max_; }
  double mean() const {
    return total_ ? static_cast<double>(sum_) / static_cast<double>(total_) : 0.0;
  }
  /// The smallest value v such that at least fraction q of the samples are ≤ v.
  std::uint64_t percentile(double q) const;

 private:
  std::array<std::uint32_t, kBuckets> counts_{};
  std::uint64_t total_ = 0;
  std::uint64_t max_ = 0;
  std::uint64_t sum_ = 0;
};

}  // namespace naokick::motion

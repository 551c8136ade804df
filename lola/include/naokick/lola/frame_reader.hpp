#pragma once
// Turns a byte stream into sensor frames: collects short reads, and when several frames are
// queued keeps only the newest (the robot's state now matters, not 24 ms ago).

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "naokick/lola/decode.hpp"
#include "naokick/lola/frames.hpp"

namespace naokick::lola {

struct ReaderStats {
  std::uint64_t frames = 0;   // complete, valid frames handed out
  std::uint64_t dropped = 0;  // valid frames skipped because a newer one was queued
  std::uint64_t invalid = 0;  // framed but faulty (wrong type, missing key, …)
  std::uint64_t resyncs = 0;  // buffer thrown away after bytes that are not msgpack
  DecodeResult lastFault;     // the most recent fault, for the report
};

/// What a look at the buffer found.
enum class TakeResult : std::uint8_t {
  Nothing,      // no complete frame yet
  Frame,        // `out` holds the newest valid frame
  FaultyFrame,  // only faulty frames arrived: answer them anyway, with a safe command
};

class FrameReader {
 public:
  /// Where the next read may put bytes. Never empty: a full buffer is resynchronised first.
  std::span<char> writable();
  /// `n` bytes were read into writable().
  void commit(std::size_t n) { size_ += n; }
  /// Real-time safe. Decodes every complete frame in the buffer; the newest valid one goes to
  /// `out`. Incomplete bytes stay for the next read.
  TakeResult takeNewest(FrameDecoder& decoder, SensorFrame& out);
  void clear() { size_ = 0; }
  std::size_t buffered() const { return size_; }
  const ReaderStats& stats() const { return stats_; }
  /// The bytes of the frame takeNewest() last handed out (valid or faulty), for recording.
  std::span<const char> lastFrameBytes() const { return {lastBytes_.data(), lastSize_}; }

 private:
  void keepBytes(std::size_t start, std::size_t n);
  std::array<char, kMaxFrameBytes> lastBytes_{};
  std::size_t lastSize_ = 0;
  std::array<char, 4 * kMaxFrameBytes> buffer_{};
  std::size_t size_ = 0;
  ReaderStats stats_;
  SensorFrame scratch_;
};

}  // namespace naokick::lola

#pragma once
// Turns a byte stream into sensor frames: collects short reads, decodes every complete frame as
// soon as its bytes are in (so the buffer never fills with valid frames), and when several
// frames are queued keeps only the newest (the robot's state now matters, not 24 ms ago).
// Bytes that are not a frame (garbage, a frame longer than kMaxFrameBytes) are skipped to the
// next plausible frame start (a map whose first key is a string) and count as one fault,
// however many reads they span. A cut-off frame parses on into the next one; a valid frame
// found inside such a faulty or overlong value is where the stream goes on. A valid frame
// whose start a cut-off one swallowed while it was still arriving may be lost with it; the
// frames after it are read.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "naokick/lola/decode.hpp"
#include "naokick/lola/frames.hpp"

namespace naokick::lola {

class FrameLogWriter;

struct ReaderStats {
  std::uint64_t frames = 0;        // complete, valid frames handed out
  std::uint64_t dropped = 0;       // valid frames skipped because a newer one was queued (stale)
  std::uint64_t invalid = 0;       // framed but faulty (wrong type, missing key, …)
  std::uint64_t resyncs = 0;       // runs of bytes that are not a frame (each counted once)
  std::uint64_t skippedBytes = 0;  // the bytes of those runs
  std::uint64_t overflows = 0;     // buffer full because decode() was not called: never in use
  DecodeResult lastFault;          // the most recent fault, for the report
};

/// What a look at the buffer found.
enum class TakeResult : std::uint8_t {
  Nothing,      // no complete frame yet
  Frame,        // `out` holds the newest valid frame
  FaultyFrame,  // only faulty frames (or skipped bytes) arrived: answer once, with a safe command
};

class FrameReader {
 public:
  /// Where the next read may put bytes. Never empty; at least 3 × kMaxFrameBytes when decode()
  /// (or takeNewest()) runs after every commit().
  std::span<char> writable();
  /// `n` bytes were read into writable().
  void commit(std::size_t n) { size_ += n; }
  /// Real-time safe. Decodes every complete frame buffered: the newest valid one is kept for
  /// takeNewest() (an older one it replaces is stale), faulty frames and skipped bytes are
  /// counted; each is pushed to the recorder, if there is one, with its kind.
  void decode(FrameDecoder& decoder);
  /// Real-time safe. decode(), then hands out the newest valid frame kept since the last call
  /// (into `out`), or says that only faulty ones came. Incomplete bytes stay for the next read.
  TakeResult takeNewest(FrameDecoder& decoder, SensorFrame& out);
  /// Forgets everything buffered (a new connection).
  void clear();
  std::size_t buffered() const { return size_; }
  const ReaderStats& stats() const { return stats_; }
  /// The bytes of the frame takeNewest() last handed out (valid or faulty), for recording.
  std::span<const char> lastFrameBytes() const { return {lastBytes_.data(), lastSize_}; }
  /// Stale and faulty frames and skipped bytes go here (Answered ones are the caller's to
  /// record, with its reply). Null: nothing is recorded.
  void setRecorder(FrameLogWriter* recorder) { recorder_ = recorder; }

 private:
  using FrameBytes = std::array<char, kMaxFrameBytes>;
  std::size_t plausibleStart(std::size_t from) const;
  std::size_t validFrameWithin(FrameDecoder& decoder, std::size_t from, std::size_t to);
  void skip(std::size_t from, std::size_t to);
  void flushSkipped();
  void onValid(std::span<const char> bytes);
  void onFaulty(const DecodeResult& r, std::span<const char> bytes);

  std::array<char, 4 * kMaxFrameBytes> buffer_{};
  std::size_t size_ = 0;
  SensorFrame scratch_;
  SensorFrame newest_;  // the newest valid frame not yet handed out
  FrameBytes newestBytes_{};
  std::size_t newestSize_ = 0;
  bool hasNewest_ = false;
  FrameBytes faultBytes_{};  // the newest faulty frame
  std::size_t faultSize_ = 0;
  bool faultPending_ = false;  // a fault not yet answered
  bool skipping_ = false;      // inside a run of bytes that are not a frame
  FrameBytes skipped_{};       // that run's bytes, recorded in pieces of at most kMaxFrameBytes
  std::size_t skippedSize_ = 0;
  FrameBytes lastBytes_{};
  std::size_t lastSize_ = 0;
  FrameLogWriter* recorder_ = nullptr;
  ReaderStats stats_;
};

}  // namespace naokick::lola

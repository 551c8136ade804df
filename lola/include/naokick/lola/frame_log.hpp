#pragma once
// The log format for recorded LoLA frames (docs/frame-log.md). A file is a sequence of msgpack
// values, each self-delimiting:
//   header:  ["naokick-frame-log", 2, <unix time ns at start: uint>]
//   record:  [<ns since start: uint>, <direction: 0 robot→module (sensor), 1 module→robot
//            (actuator)>, <the frame's bytes as they crossed the socket: bin>]
//            or the same with a 4th element, the frame's kind (1 stale, 2 faulty; absent: 0)
// Frames are kept raw so that a replay sends exactly what the robot sent. Version 1 logs (no
// kinds) are read too.

#include <array>
#include <atomic>
#include <boost/lockfree/spsc_queue.hpp>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "naokick/lola/frames.hpp"

namespace naokick::lola {

inline constexpr std::string_view kFrameLogMagic = "naokick-frame-log";
inline constexpr std::uint32_t kFrameLogVersion = 2;

enum class Direction : std::uint8_t { Sensor = 0, Actuator = 1 };

/// What became of a sensor frame. Actuator records are always Answered (sent).
enum class FrameKind : std::uint8_t {
  Answered = 0,  // decoded and answered (the reply is the next actuator record)
  Stale = 1,     // valid, but a newer frame was queued behind it: not answered
  Faulty = 2,    // failed to decode (or bytes skipped to resynchronise); answered safely once
};
inline constexpr std::size_t kFrameKindCount = 3;

struct LogRecord {
  std::uint64_t timeNs = 0;  // since the log started
  Direction direction = Direction::Sensor;
  std::vector<char> bytes;
  FrameKind kind = FrameKind::Answered;
};

/// What a recorder took, by kind (sensor frames) and actuator frames.
struct RecorderCounts {
  std::array<std::uint64_t, kFrameKindCount> sensor{};  // indexed by FrameKind
  std::uint64_t actuator = 0;
  std::uint64_t dropped = 0;  // ring full or frame too large
};

/// Writes a frame log from a real-time thread: push() copies the frame into a preallocated
/// lock-free ring; a writer thread does the file I/O. When the ring is full a record is dropped
/// and counted, never waited for.
class FrameLogWriter {
 public:
  /// Not real-time safe: opens the file (throws std::runtime_error naming it on failure).
  explicit FrameLogWriter(const std::string& path);
  ~FrameLogWriter();
  FrameLogWriter(const FrameLogWriter&) = delete;
  FrameLogWriter& operator=(const FrameLogWriter&) = delete;

  /// Real-time safe: no allocation, no lock, no I/O. One producer thread only.
  void push(Direction direction, std::span<const char> bytes, FrameKind kind = FrameKind::Answered);
  std::uint64_t dropped() const { return dropped_.load(std::memory_order_relaxed); }
  /// Records taken into the ring, by kind. Safe from any thread.
  RecorderCounts counts() const;
  std::uint64_t written() const { return written_.load(std::memory_order_relaxed); }

 private:
  struct Slot {
    std::uint64_t timeNs;
    Direction direction;
    FrameKind kind;
    std::uint16_t size;
    std::array<char, kMaxFrameBytes> bytes;
  };
  void drain();

  std::FILE* file_ = nullptr;
  std::chrono::steady_clock::time_point start_;
  std::unique_ptr<boost::lockfree::spsc_queue<Slot, boost::lockfree::capacity<1024>>> ring_;
  std::unique_ptr<Slot> staging_;
  std::atomic<std::uint64_t> dropped_{0};
  std::atomic<std::uint64_t> written_{0};
  std::array<std::atomic<std::uint64_t>, kFrameKindCount> sensorPushed_{};
  std::atomic<std::uint64_t> actuatorPushed_{0};
  std::atomic<bool> stop_{false};
  std::jthread thread_;
};

/// Reads a frame log. Not real-time safe.
class FrameLogReader {
 public:
  /// Throws std::runtime_error naming the file and the fault (missing, not a frame log, …).
  explicit FrameLogReader(const std::string& path);
  /// The next record, or nothing at the end. Throws naming the byte offset on a damaged
  /// record: a declared length beyond kMaxFrameBytes, a record that is not [time, direction,
  /// bin(, kind)], or one that claims more bytes than a record can have while the file goes on.
  std::optional<LogRecord> next();
  std::uint64_t startUnixNs() const { return startUnixNs_; }
  std::uint32_t version() const { return version_; }
  /// Bytes at the end that were not a complete record (a log cut short mid-write), and where.
  std::size_t unreadBytes() const { return unreadBytes_; }
  std::size_t unreadOffset() const { return unreadOffset_; }

 private:
  std::string path_;
  std::vector<char> data_;
  std::size_t offset_ = 0;
  std::uint64_t startUnixNs_ = 0;
  std::uint32_t version_ = 0;
  std::size_t unreadBytes_ = 0;
  std::size_t unreadOffset_ = 0;
};

/// The most bytes one record can take: a frame of kMaxFrameBytes and its array, time,
/// direction, kind and bin header.
inline constexpr std::size_t kMaxRecordBytes = kMaxFrameBytes + 32;

/// Reads a whole log. Not real-time safe.
std::vector<LogRecord> readFrameLog(const std::string& path);

}  // namespace naokick::lola

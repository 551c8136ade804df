#pragma once
// The log format for recorded LoLA frames (docs/frame-log.md). A file is a sequence of msgpack
// values, each self-delimiting:
//   header:  ["naokick-frame-log", 1, <unix time ns at start: uint>]
//   record:  [<ns since start: uint>, <direction: 0 robot→module (sensor), 1 module→robot
//            (actuator)>, <the frame's bytes as they crossed the socket: bin>]
// Frames are kept raw so that a replay sends exactly what the robot sent.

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
inline constexpr std::uint32_t kFrameLogVersion = 1;

enum class Direction : std::uint8_t { Sensor = 0, Actuator = 1 };

struct LogRecord {
  std::uint64_t timeNs = 0;  // since the log started
  Direction direction = Direction::Sensor;
  std::vector<char> bytes;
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

  /// Real-time safe: no allocation, no lock, no I/O.
  void push(Direction direction, std::span<const char> bytes);
  std::uint64_t dropped() const { return dropped_.load(std::memory_order_relaxed); }
  std::uint64_t written() const { return written_.load(std::memory_order_relaxed); }

 private:
  struct Slot {
    std::uint64_t timeNs;
    Direction direction;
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
  std::atomic<bool> stop_{false};
  std::jthread thread_;
};

/// Reads a frame log. Not real-time safe.
class FrameLogReader {
 public:
  /// Throws std::runtime_error naming the file and the fault (missing, not a frame log, …).
  explicit FrameLogReader(const std::string& path);
  /// The next record, or nothing at the end. Throws on a damaged record (not at a clean end).
  std::optional<LogRecord> next();
  std::uint64_t startUnixNs() const { return startUnixNs_; }

 private:
  std::string path_;
  std::vector<char> data_;
  std::size_t offset_ = 0;
  std::uint64_t startUnixNs_ = 0;
};

/// Reads a whole log. Not real-time safe.
std::vector<LogRecord> readFrameLog(const std::string& path);

}  // namespace naokick::lola

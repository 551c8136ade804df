#pragma once
// Hands log events from the motion thread to a logging thread through a lock-free ring, so
// that the loop never waits on the terminal or a file.

#include <atomic>
#include <boost/lockfree/spsc_queue.hpp>
#include <cstdint>
#include <thread>

#include "naokick/motion/motion_module.hpp"

namespace naokick::app {

enum class EventKind : std::uint8_t {
  StateChanged,
  Connected,
  Disconnected,
  FaultyFrame,
  Overrun,  // value: the tick's time in µs
  Info
};

struct Event {
  EventKind kind = EventKind::Info;
  std::uint64_t frame = 0;
  motion::State from = motion::State::Limp;
  motion::State to = motion::State::Limp;
  std::uint64_t value = 0;
};

class EventLog {
 public:
  EventLog();
  ~EventLog();
  /// Real-time safe: never blocks; a full ring drops the event and counts it.
  void post(const Event& e) {
    if (!ring_.push(e)) dropped_.fetch_add(1, std::memory_order_relaxed);
  }

 private:
  void run(std::stop_token stop);
  boost::lockfree::spsc_queue<Event, boost::lockfree::capacity<256>> ring_;
  std::atomic<std::uint64_t> dropped_{0};
  std::jthread thread_;
};

}  // namespace naokick::app

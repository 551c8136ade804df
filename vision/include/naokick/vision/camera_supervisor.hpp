#pragma once
// Keeps a camera running: owns a FrameSource and a FrameHealth, and on an error, a stall or a
// freeze closes the source and opens it again after a back-off (100 ms doubling to 2 s by
// default, back to the start once the source delivers healthy frames again). Every such step is
// an event for the caller to log, and a counter for reports. Time is passed in; poll() does at
// most one open or one grab, so it never blocks longer than the source's slowest call.

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <opencv2/core.hpp>
#include <string>

#include "naokick/vision/capture_settings.hpp"
#include "naokick/vision/frame_health.hpp"
#include "naokick/vision/frame_source.hpp"

namespace naokick::vision {

enum class CameraEventKind { Opened, OpenFailed, Error, Stalled, Frozen, Reopened };

/// "opened", "open_failed", "error", "stalled", "frozen", "reopened".
const char* toString(CameraEventKind kind);

struct CameraEvent {
  CameraEventKind kind = CameraEventKind::Error;
  std::string message;  // names the source and what happened; the faults add the retry delay
  std::chrono::steady_clock::time_point at{};
};

struct CameraCounters {
  std::uint64_t frames = 0;      // healthy frames handed out
  std::uint64_t noFrameYet = 0;  // polls that found nothing new
  std::uint64_t opened = 0;      // the first successful open (0 or 1)
  std::uint64_t reopened = 0;    // successful opens after a fault
  std::uint64_t openFailed = 0;
  std::uint64_t errors = 0;
  std::uint64_t stalls = 0;
  std::uint64_t freezes = 0;
};

struct SupervisorSettings {
  FrameHealthSettings health;
  std::chrono::steady_clock::duration reopenBackoffInitial = std::chrono::milliseconds(100);
  std::chrono::steady_clock::duration reopenBackoffMax = std::chrono::seconds(2);
};

/// The supervisor's part of the `capture:` settings.
SupervisorSettings supervisorSettings(const CaptureSettings& capture);

class CameraSupervisor {
 public:
  using Clock = std::chrono::steady_clock;
  using EventHandler = std::function<void(const CameraEvent&)>;

  /// The source is opened by the first poll. `onEvent` may be empty.
  CameraSupervisor(std::unique_ptr<FrameSource> source, SupervisorSettings settings,
                   EventHandler onEvent);
  ~CameraSupervisor();
  CameraSupervisor(const CameraSupervisor&) = delete;
  CameraSupervisor& operator=(const CameraSupervisor&) = delete;

  /// One step at `now`. Closed: opens the source if the back-off has passed (and returns false).
  /// Open: grabs once; true if `out` holds a new healthy frame. A frame that completes a freeze
  /// is not handed out (false), though it is in `out`.
  bool poll(Clock::time_point now, cv::Mat& out);

  const CameraCounters& counters() const { return counters_; }
  bool isOpen() const { return open_; }
  /// When a closed source is opened next.
  Clock::time_point nextOpenAt() const { return nextOpenAt_; }
  /// The wait before the next reopen after the next fault.
  Clock::duration backoff() const { return backoff_; }
  const FrameHealth& health() const { return health_; }
  const FrameSource& source() const { return *source_; }

 private:
  void tryOpen(Clock::time_point now);
  void fault(CameraEventKind kind, const std::string& what, Clock::time_point now);
  void emit(CameraEventKind kind, std::string message, Clock::time_point now);

  std::unique_ptr<FrameSource> source_;
  SupervisorSettings settings_;
  EventHandler onEvent_;
  FrameHealth health_;
  CameraCounters counters_;
  bool open_ = false;
  bool everOpened_ = false;
  int framesSinceOpen_ = 0;
  Clock::time_point nextOpenAt_{};  // the epoch: the first poll opens
  Clock::duration backoff_;
};

}  // namespace naokick::vision

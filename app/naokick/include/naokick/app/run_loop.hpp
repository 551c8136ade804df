#pragma once
// The motion thread's loop: block on LoLA, tick, answer, repeat — until the module is done.

#include <atomic>
#include <chrono>
#include <cstdint>

#include "naokick/app/approach.hpp"
#include "naokick/app/auto_kick.hpp"
#include "naokick/app/event_log.hpp"
#include "naokick/app/walk_steering.hpp"
#include "naokick/lola/client.hpp"
#include "naokick/lola/frame_log.hpp"
#include "naokick/motion/latency_histogram.hpp"
#include "naokick/motion/motion_module.hpp"
#include "naokick/walk/leg_odometry.hpp"

namespace naokick::app {

struct LoopOptions {
  bool standAtStart = false;
  lola::FrameLogWriter* recorder = nullptr;  // optional
  const std::atomic<bool>* stop = nullptr;   // set by SIGINT/SIGTERM
  std::uint64_t maxFrames = 0;               // 0: no limit; otherwise stop after this many
  /// Played once the robot stands: the kick (--kick-ball) or the walk (--walk).
  const model::JointTrajectory* play = nullptr;
  /// --kicks: play `play` this many times. The module plays a trajectory once per pointer, so
  /// the plays alternate between `play` and this copy of it.
  std::uint64_t kicks = 1;
  const model::JointTrajectory* kickAgain = nullptr;
  bool once = false;             // after the kick (or at once, if there is none) sit down and exit
  AutoKick* autoKick = nullptr;  // --auto: vision and planning decide the kick
  /// Updated from every valid frame once its reply is sent (the walk's odometry; optional).
  walk::LegOdometry* odometry = nullptr;
  /// --approach: the walk (as `play`), then the kick it plans; needs `odometry`.
  Approach* approach = nullptr;
  /// --walk-random: the walk (as `play`) and its continuations as its velocity changes.
  WalkSteering* steering = nullptr;
  std::uint64_t overrunBudgetUs = 1000;  // a longer tick is counted (and logged) as an overrun
  /// The frame the caller already received (to learn the robot's ids), and when: answered
  /// first if it is younger than kFirstFrameMaxAge, else left for the next (LoLA's newest).
  const lola::SensorFrame* firstFrame = nullptr;
  std::chrono::steady_clock::time_point firstFrameAt{};
  /// Once asked to stop, the loop leaves when no reply to a valid frame has gone out for this
  /// long (LoLA silent, not reading, sending garbage or half a frame): nothing can sit then.
  std::chrono::milliseconds stopWithoutLoLA{1000};
  /// …and in any case this long after the stop: the sit and the release, and a margin.
  std::chrono::milliseconds stopGrace{4500};
};

/// Half a cycle: an answer later than this would come after LoLA's next frame.
inline constexpr std::chrono::milliseconds kFirstFrameMaxAge{6};

enum class ExitReason : std::uint8_t {
  Finished,
  LostLoLAWhileStopping,  // no reply went out for LoopOptions::stopWithoutLoLA after a stop
  StopTimedOut,           // not done LoopOptions::stopGrace after a stop
  EncodeFailed,           // no answer could be encoded any more, even the fault's
  Fault,  // a fault (the module's fault()): held, sat down and released, then exited
};
std::string_view exitReasonName(ExitReason r);

struct LoopReport {
  std::uint64_t framesAnswered = 0;
  std::uint64_t faultyFrames = 0;
  std::uint64_t sendFailures = 0;    // replies that found no connection or failed
  std::uint64_t repliesNotSent = 0;  // skipped or left part-written (SendResult other than Sent)
  ExitReason reason = ExitReason::Finished;
  motion::LatencyHistogram tickMicros;  // compute time of one tick (decode excluded)
  std::uint64_t overruns = 0;           // ticks longer than LoopOptions::overrunBudgetUs
  std::uint64_t worstTickUs = 0;
  std::uint64_t tickExceptions = 0;  // ticks that threw: each a fault, answered safely
};

/// The tick's error boundary: runs `tick` (the module's tick or tickWithoutSensors) and returns
/// its command. Should it throw, the module is told (onFault: hold, then sit down) and the
/// command is the module's next, from the fault's state; should that throw too, the last safe
/// command with the stiffness let down at the safety filter's rate. Real-time (no allocation:
/// what() is not copied).
template <typename Tick>
const lola::ActuatorFrame& guardedTick(motion::MotionModule& module, LoopReport& report,
                                       Tick&& tick) noexcept {
  try {
    return tick();
  } catch (...) {
    ++report.tickExceptions;
  }
  module.onFault(motion::Fault::TickThrew);
  try {
    return module.tickWithoutSensors(motion::Requests{});
  } catch (...) {
    ++report.tickExceptions;
  }
  return module.releaseLastSafeCommand();
}

/// Not real-time safe as a whole (it waits on the socket); everything between a frame's
/// arrival and its answer is.
void runLoop(lola::Client& client, motion::MotionModule& module, EventLog& events,
             const LoopOptions& options, LoopReport& report);

}  // namespace naokick::app

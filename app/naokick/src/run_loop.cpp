#include "naokick/app/run_loop.hpp"

#include <algorithm>
#include <chrono>

#include "naokick/lola/cycle.hpp"
#include "naokick/lola/encode.hpp"

namespace naokick::app {

using Clock = std::chrono::steady_clock;

std::string_view exitReasonName(ExitReason r) {
  switch (r) {
    case ExitReason::Finished:
      return "finished";
    case ExitReason::LostLoLAWhileStopping:
      return "lost-lola-while-stopping";
    case ExitReason::StopTimedOut:
      return "stop-timed-out";
    case ExitReason::EncodeFailed:
      return "encode-failed";
    case ExitReason::Fault:
      return "fault";
  }
  return "?";
}

namespace {

/// The loop's own state between frames.
struct Loop {
  lola::Client& client;
  motion::MotionModule& module;
  EventLog& events;
  const LoopOptions& options;
  LoopReport& report;
  lola::FrameBuffer out;
  motion::Requests requests;   // what the next tick is asked (AutoKick sets `play` after a tick)
  Clock::time_point stopAt{};  // when a stop was first asked
  Clock::time_point lastDelivered{};  // when a reply to a valid frame last went out whole
  std::uint64_t stallsAtStop = 0;     // client.stalledPeers() when the stop was asked
  std::uint64_t frame = 0;

  /// Encodes and sends one answer, timing the tick from `t0`. False when nothing could be
  /// encoded. `validFrame`: the sensor frame it answers was valid (recorded as Answered; stale and
  /// faulty frames the client's reader records).
  bool answer(const lola::ActuatorFrame& cmd, Clock::time_point t0, bool validFrame) {
    if (!lola::encodeActuator(cmd, out)) {
      module.onFault(motion::Fault::EncodeFailed);
      if (!lola::encodeActuator(module.releaseLastSafeCommand(), out)) {
        report.reason = ExitReason::EncodeFailed;
        return false;
      }
    }
    const auto tickUs = static_cast<std::uint64_t>(
        std::chrono::duration_cast<std::chrono::microseconds>(Clock::now() - t0).count());
    report.tickMicros.record(tickUs);
    report.worstTickUs = std::max(report.worstTickUs, tickUs);
    if (tickUs > options.overrunBudgetUs) {
      ++report.overruns;
      // The first few, then every power of two: a slow machine must not flood the log.
      if (report.overruns <= 10 || (report.overruns & (report.overruns - 1)) == 0)
        events.post({EventKind::Overrun, frame, module.state(), module.state(), tickUs});
    }
    const lola::SendResult sent = client.send(out.bytes());
    if (sent == lola::SendResult::Failed) ++report.sendFailures;
    if (sent != lola::SendResult::Sent) ++report.repliesNotSent;
    if (sent == lola::SendResult::Sent && validFrame) lastDelivered = Clock::now();
    if (options.recorder != nullptr) {
      if (validFrame) options.recorder->push(lola::Direction::Sensor, client.lastFrameBytes());
      if (sent != lola::SendResult::Skipped)
        options.recorder->push(lola::Direction::Actuator, out.bytes());
    }
    ++report.framesAnswered;
    return true;
  }

  /// --kicks: once a play is over, the next one is asked for (a new pointer: see LoopOptions).
  void queueNextKick() {
    const std::uint64_t done = module.playsCompleted();
    if (options.play == nullptr || options.kickAgain == nullptr || done >= options.kicks) return;
    requests.play = done % 2 == 0 ? options.play : options.kickAgain;
  }

  /// --once: the job is done when the kick has been played (or there is none) and the robot
  /// stands again.
  bool onceDone() const {
    if (!options.once || module.state() != motion::State::Standing) return false;
    if (options.autoKick != nullptr) {
      const AutoOutcome o = options.autoKick->outcome();
      return o == AutoOutcome::Refused || o == AutoOutcome::GaveUp ||
             (o == AutoOutcome::Planned && module.playsCompleted() > 0);
    }
    if (options.approach != nullptr) return options.approach->done(module.playsCompleted());
    if (options.steering != nullptr) return options.steering->done(module.playsCompleted());
    return options.play == nullptr || module.playsCompleted() >= options.kicks;
  }

  bool stopAsked() const {
    const bool signalled = options.stop != nullptr && options.stop->load(std::memory_order_relaxed);
    return signalled || (options.maxFrames != 0 && frame >= options.maxFrames) || onceDone();
  }

  /// One valid frame: tick (behind the error boundary), answer, and let --auto see the result.
  bool onFrame(const lola::SensorFrame& sensors, Clock::time_point t0) {
    const lola::ActuatorFrame& cmd =
        guardedTick(module, report,
                    [&]() -> const lola::ActuatorFrame& { return module.tick(sensors, requests); });
    if (!answer(cmd, t0, true)) return false;
    if (options.odometry != nullptr) options.odometry->update(sensors, lola::kCycleS);
    queueNextKick();
    // An input from this tick for the next: the plan it hands over is played one tick later.
    if (options.autoKick != nullptr) options.autoKick->afterTick(sensors, module.state(), requests);
    if (options.steering != nullptr) options.steering->afterTick(module, requests);
    if (options.approach != nullptr && options.odometry != nullptr) {
      options.approach->afterTick(sensors, module.state(), module.playsCompleted(),
                                  options.odometry->estimate(), requests);
    }
    return true;
  }

  /// A frame that failed to decode is answered too, with the module's safe command.
  bool onFaultyFrame(Clock::time_point t0) {
    ++report.faultyFrames;
    events.post(
        {EventKind::FaultyFrame, frame, module.state(), module.state(), report.faultyFrames});
    return answer(guardedTick(module, report,
                              [&]() -> const lola::ActuatorFrame& {
                                return module.tickWithoutSensors(requests);
                              }),
                  t0, false);
  }

  /// Once asked to stop, leave when LoLA takes no replies to valid frames (silent, garbage,
  /// half a frame, gone) for stopWithoutLoLA or stops reading them (a stalled send) — nothing
  /// can sit without it — and in any case after stopGrace. Checked before each receive(), which
  /// blocks ≤ pollTimeout or one back-off.
  bool stopOverdue(Clock::time_point now) {
    if (!requests.stop) return false;
    if (stopAt == Clock::time_point{}) {
      stopAt = now;
      stallsAtStop = client.stalledPeers();
    }
    if (now - stopAt > options.stopGrace) {
      report.reason = ExitReason::StopTimedOut;
      return true;
    }
    const bool stalled = client.stalledPeers() > stallsAtStop;
    if (!stalled && now - std::max(stopAt, lastDelivered) <= options.stopWithoutLoLA) return false;
    report.reason = ExitReason::LostLoLAWhileStopping;
    return true;
  }

  void run(lola::SensorFrame& sensors) {
    requests.stand = options.standAtStart;
    requests.play = options.play;
    bool pending = false;
    if (options.firstFrame != nullptr) {
      events.post({EventKind::Connected, frame, module.state(), module.state(), 0});
      pending = Clock::now() - options.firstFrameAt < kFirstFrameMaxAge;
      if (pending) sensors = *options.firstFrame;
      if (!pending && options.recorder != nullptr)
        options.recorder->push(lola::Direction::Sensor, client.lastFrameBytes(),
                               lola::FrameKind::Stale);
    }
    for (;;) {
      requests.stop = stopAsked();
      if (stopOverdue(Clock::now())) return;
      const motion::State before = module.state();
      const lola::ReceiveStatus status =
          pending ? lola::ReceiveStatus::Frame : client.receive(sensors);
      pending = false;
      const auto t0 = Clock::now();
      switch (status) {
        case lola::ReceiveStatus::Connected:
          module.onReconnect();
          events.post({EventKind::Connected, frame, before, before, 0});
          continue;
        case lola::ReceiveStatus::Disconnected:
          events.post({EventKind::Disconnected, frame, before, before, 0});
          continue;
        case lola::ReceiveStatus::Timeout:
          continue;
        case lola::ReceiveStatus::FaultyFrame:
          if (!onFaultyFrame(t0)) return;
          break;
        case lola::ReceiveStatus::Frame:
          if (!onFrame(sensors, t0)) return;
          break;
      }
      ++frame;
      if (module.state() != before)
        events.post({EventKind::StateChanged, frame, before, module.state(), 0});
      if (module.finished()) {
        if (module.fault() != motion::Fault::None) report.reason = ExitReason::Fault;
        return;
      }
    }
  }
};

}  // namespace

void runLoop(lola::Client& client, motion::MotionModule& module, EventLog& events,
             const LoopOptions& options, LoopReport& report) {
  lola::SensorFrame sensors;
  Loop loop{client, module, events, options, report, {}, {}, {}, {}, 0, 0};
  client.setRecorder(options.recorder);
  loop.run(sensors);
  client.setRecorder(nullptr);
}

}  // namespace naokick::app

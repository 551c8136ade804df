#pragma once
// `naokick --auto`: the paper's Fig. 6 flow. A vision thread grabs camera frames (V4L2 or image
// files), finds the ball (bottom camera) and the goal posts (top camera), places them with the
// DMS and hands a Percept to the motion loop through a lock-free single-slot mailbox. The loop
// decides: standing still with the head at the DMS pose and a placed ball and target, it asks
// for a plan (another mailbox); the same thread plans — far longer than a tick — and hands the
// trajectory back through an atomic pointer. The loop never waits for vision or planning.

#include <atomic>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>

#include "naokick/app/kick_setup.hpp"
#include "naokick/app/naokick_config.hpp"
#include "naokick/kick/plan_summary.hpp"
#include "naokick/lola/frames.hpp"
#include "naokick/motion/motion_module.hpp"
#include "naokick/vision/latest_mailbox.hpp"
#include "naokick/vision/percept.hpp"

namespace naokick::app {

struct AutoKickOptions {
  std::string bottomCamera;  // V4L2 device of the bottom camera ...
  std::string bottomImages;  // ... or a folder / file of 640×480 images
  std::string topCamera;     // optional: the goal from the top camera ...
  std::string topImages;
  kick::KickRequestText target;  // ... or a fixed target / goal in {R} (target or goal set)
  double settleS = 0.5;          // standing this long before the percept counts
  double giveUpS = 10.0;         // standing this long without a ball and target: report, stop
};

/// What the loop says to the vision thread each tick (plain numbers).
struct LoopState {
  double headYawRad = 0.0;
  double headPitchRad = 0.0;
};

/// The loop's plan request: the percept to plan from.
struct PlanRequest {
  vision::Percept percept;
};

enum class AutoOutcome : std::uint8_t { Running, Planned, Refused, GaveUp };

class AutoKick {
 public:
  /// Loads the DMS weights named in the config and opens nothing yet; throws
  /// config::ConfigError / std::invalid_argument on bad config or options. Keeps a reference
  /// to `config`: it must outlive this.
  AutoKick(const AutoKickOptions& options, const NaokickConfig& config);
  ~AutoKick();  // stops and joins the thread
  AutoKick(const AutoKick&) = delete;
  AutoKick& operator=(const AutoKick&) = delete;

  /// Starts the vision thread.
  void start();
  /// Stops and joins it (before summary()).
  void stop();

  /// Real-time: called by the loop after every tick with that tick's frame and the state it
  /// left. Passes the head pose on, takes the newest percept, asks for a plan when the robot
  /// has stood still long enough, and sets `nextTick.play` once the plan is there: an input
  /// from this tick, so the play starts one tick (12 ms) after the plan arrives.
  void afterTick(const lola::SensorFrame& sensors, motion::State stateAfterTick,
                 motion::Requests& nextTick) noexcept;

  /// Real-time: the flow has an outcome (planned and played, refused, or gave up).
  AutoOutcome outcome() const noexcept { return outcome_.load(std::memory_order_acquire); }
  const model::JointTrajectory* trajectory() const noexcept {
    return planned_.load(std::memory_order_acquire);
  }

  /// After stop(): what happened, for the report (percepts, detections, the plan).
  nlohmann::json summary() const;

 private:
  void run(std::stop_token stop);
  void plan(const vision::Percept& p);

  struct Impl;
  std::unique_ptr<Impl> impl_;
  vision::LatestMailbox<LoopState> loopState_;
  vision::LatestMailbox<vision::Percept> percepts_;
  vision::LatestMailbox<PlanRequest> planRequests_;
  std::atomic<const model::JointTrajectory*> planned_{nullptr};
  std::atomic<AutoOutcome> outcome_{AutoOutcome::Running};
  // The loop's own state (touched by the motion thread only).
  vision::Percept latest_{};
  std::uint64_t standingTicks_ = 0;
  bool asked_ = false;
  std::jthread thread_;
};

}  // namespace naokick::app

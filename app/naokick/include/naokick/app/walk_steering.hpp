#pragma once
// A walk whose velocity changes while it goes (`naokick --walk-random SEED --for S`, and the
// run-time requests to come): the first walk is planned from the stand before anything moves;
// a planning thread of its own then carries it on. For each change, and for a renewal kRenewS
// before the walk that plays would stop (when the time is not up), it plans the walk's
// continuation (walk::planWalkOn) from the first step boundary at or after the change's time
// and at least kLeadS ahead of what the tick plays, as soon as the walk before it plays, and
// hands it to the loop as a motion::Continuation; the module switches to it on that cycle.
// A continuation that comes too late is planned again from a later boundary (in a lockstep
// simulation the body can run ahead of the planner). The loop and the
// planner share only atomics: what plays and where, one way; the continuation, the other.

#include <atomic>
#include <memory>
#include <nlohmann/json.hpp>
#include <thread>
#include <vector>

#include "naokick/app/naokick_config.hpp"
#include "naokick/motion/motion_module.hpp"
#include "naokick/walk/velocity_changes.hpp"
#include "naokick/walk/walk_plan.hpp"

namespace naokick::app {

class WalkSteering {
 public:
  /// Plans the first walk (the first change, at 0 s) from the stand; `forS` is the whole
  /// walk's time. Keeps a reference to `config`. Not real-time safe.
  WalkSteering(const NaokickConfig& config, std::vector<walk::VelocityChange> changes, double forS);
  ~WalkSteering();  // stops and joins the planning thread
  WalkSteering(const WalkSteering&) = delete;
  WalkSteering& operator=(const WalkSteering&) = delete;

  /// The first walk, to play first; null when it was refused (its message in summary()).
  const model::JointTrajectory* walk() const { return firstWalk_; }
  void start();
  void stop();

  /// Real-time: after every tick. Tells the planner what plays and where; asks the next tick
  /// for the continuation the planner handed over, until the module has taken or passed it.
  void afterTick(const motion::MotionModule& module, motion::Requests& nextTick) noexcept;
  /// Real-time: every change has been planned, the last walk has been played to its end.
  bool done(std::uint64_t playsCompleted) const noexcept;

  /// After stop(): each change, when and from which boundary it was walked, and the plans.
  nlohmann::json summary() const;

  /// A continuation starts on a boundary at least this far ahead of the tick (the planning's
  /// time; a few ms a second walked on a laptop, several times that on the robot's Atom).
  static constexpr double kLeadS = 0.35;
  /// A walk is renewed at its velocity when less than this is left of it at speed.
  static constexpr double kRenewS = 3.0;

 private:
  struct Offer {
    std::unique_ptr<walk::WalkPlan> plan;
    motion::Continuation continuation;
    walk::VelocityChange change;
    bool renewal = false;
    double endsAtS = 0.0;  // walk time at which the offered walk stops
  };
  void run(std::stop_token stop);
  /// One look at what plays: the offer taken or missed, the next change or a renewal planned.
  void step();
  /// Plans `change` on from the first boundary of the playing walk at or after walk time `atS`
  /// and ≥ kLeadS ahead of `index`, and offers it; false when none can be planned (refused, or
  /// the walk ends before such a boundary).
  bool offer(const walk::VelocityChange& change, std::size_t index, double atS, bool renewal);
  double walkTimeS() const;

  const NaokickConfig& config_;
  std::vector<walk::VelocityChange> changes_;
  double forS_ = 0.0;
  const model::JointTrajectory* firstWalk_ = nullptr;
  // The planner's (summary() reads them after the thread stopped).
  std::unique_ptr<walk::WalkPlan> current_;  // the walk that plays (or is about to)
  std::unique_ptr<Offer> offered_;           // handed over, not yet taken
  std::size_t nextChange_ = 1;
  walk::VelocityChange velocity_;  // the one walked now
  double endsAtS_ = 0.0;           // walk time at which the current walk is planned to stop
  nlohmann::json log_ = nlohmann::json::array();
  std::uint64_t offers_ = 0, taken_ = 0, missed_ = 0, refused_ = 0;
  // Between the threads.
  std::atomic<const model::JointTrajectory*> playing_{nullptr};  // loop → planner
  std::atomic<std::size_t> playIndex_{0};
  std::atomic<std::uint64_t> walkTicks_{0};
  std::atomic<const motion::Continuation*> handover_{nullptr};  // planner → loop
  std::atomic<bool> finished_{false};
  // The loop's own.
  std::jthread thread_;
};

}  // namespace naokick::app

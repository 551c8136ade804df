#include "naokick/app/walk_steering.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <numbers>

#include "naokick/lola/cycle.hpp"

namespace naokick::app {
namespace {

/// A change's velocity at `share` of it, held for `forS`.
walk::WalkRequest requestOf(const walk::VelocityChange& v, double share, double forS) {
  return walk::velocityRequest(share * v.vxMps, share * v.vyMps, share * v.omegaRadPerS, forS);
}

/// Where a joint would be too fast at the limits' edge, the same direction is walked slower:
/// `plan(share)` at each of these until one is accepted or refused for another reason.
template <typename Plan>
walk::WalkPlan slowerWhereTooFast(const Plan& plan) {
  walk::WalkPlan w;
  for (double share : {1.0, 0.8, 0.65, 0.5}) {
    w = plan(share);
    if (w.accepted || !w.speedRefused) break;
  }
  return w;
}

nlohmann::json velocityJson(const walk::VelocityChange& v) {
  return {v.vxMps, v.vyMps, v.omegaRadPerS * 180.0 / std::numbers::pi};
}

}  // namespace

WalkSteering::WalkSteering(const NaokickConfig& config, std::vector<walk::VelocityChange> changes,
                           double forS)
    : config_(config), changes_(std::move(changes)), forS_(forS) {
  if (changes_.empty()) changes_.push_back({});
  velocity_ = changes_.front();
  const double firstS = std::min(config.walk.longestWalkS, forS_);
  current_ = std::make_unique<walk::WalkPlan>(slowerWhereTooFast([&](double share) {
    return walk::planWalk(config.walkBody(), config.walk, requestOf(velocity_, share, firstS));
  }));
  endsAtS_ = firstS;
  log_.push_back({{"at_s", 0.0},
                  {"velocity", velocityJson(velocity_)},
                  {"walk", walk::walkSummary(*current_)}});
  if (current_->accepted) {
    firstWalk_ = current_->trajectory.get();
  } else {
    spdlog::error("walk: {}; standing instead", current_->message);
  }
}

WalkSteering::~WalkSteering() { stop(); }

void WalkSteering::start() {
  if (walk() == nullptr) {
    finished_.store(true);
    return;
  }
  thread_ = std::jthread([this](std::stop_token stop) { run(stop); });
}

void WalkSteering::stop() {
  thread_.request_stop();
  if (thread_.joinable()) thread_.join();
}

void WalkSteering::run(std::stop_token stop) {
  while (!stop.stop_requested() && !finished_.load()) {
    step();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

double WalkSteering::walkTimeS() const {
  return static_cast<double>(walkTicks_.load()) * lola::kCycleS;
}

void WalkSteering::step() {
  const model::JointTrajectory* playing = playing_.load();
  const std::size_t index = playIndex_.load();
  if (offered_) {
    if (handover_.load() != nullptr) return;  // the loop has not picked it up yet
    const motion::Continuation& c = offered_->continuation;
    if (playing == c.with) {  // taken: the walk that played before is no longer read
      current_ = std::move(offered_->plan);
      velocity_ = offered_->change;
      endsAtS_ = offered_->endsAtS;
      offered_.reset();
      ++taken_;
    } else if (playing != c.from || index > c.at) {
      ++missed_;
      log_.back()["missed"] = true;
      const Offer late = std::move(*offered_);
      offered_.reset();
      if (playing == current_->trajectory.get())
        offer(late.change, index, late.change.atS, late.renewal);
    }
    return;
  }
  if (playing != current_->trajectory.get()) {
    // Not started yet, or the last walk is over: then nothing more will be continued.
    if (walkTicks_.load() > 0 && playing == nullptr) finished_.store(true);
    return;
  }
  // The next change, or a renewal where the walk would stop before it: planned at once, for the
  // first boundary at or after its time, so that a lockstep body running ahead still meets it.
  const bool changeLeft = nextChange_ < changes_.size();
  const double renewAtS = endsAtS_ - kRenewS;
  const bool renew = endsAtS_ < forS_ - config_.walk.stepS &&
                     (!changeLeft || renewAtS < changes_[nextChange_].atS);
  if (renew) {
    if (!offer(velocity_, index, renewAtS, true)) endsAtS_ = forS_;  // nothing to renew from
  } else if (changeLeft) {
    const walk::VelocityChange& change = changes_[nextChange_++];
    offer(change, index, change.atS, false);
  } else {
    finished_.store(true);  // the walk that plays ends the whole: nothing more to plan
  }
}

bool WalkSteering::offer(const walk::VelocityChange& change, std::size_t index, double atS,
                         bool renewal) {
  // The boundary's walk time: now, plus its ticks ahead of the one that plays.
  const double now = walkTimeS();
  const auto walkTimeOf = [&](const walk::WalkBoundary& w) {
    return now + (static_cast<double>(w.tick) - static_cast<double>(index)) * lola::kCycleS;
  };
  const double earliestS = std::max(atS, now + kLeadS);
  const auto& bs = current_->boundaries;
  const auto b = std::find_if(bs.begin(), bs.end(), [&](const walk::WalkBoundary& w) {
    return w.tick >= index && walkTimeOf(w) >= earliestS;
  });
  nlohmann::json entry{
      {"at_s", change.atS}, {"velocity", velocityJson(change)}, {"renewal", renewal}};
  if (b == bs.end()) {
    entry["message"] = "no step boundary ahead: the walk is ending";
    log_.push_back(entry);
    return false;
  }
  const double boundaryS = walkTimeOf(*b);
  const double forS = std::min(config_.walk.longestWalkS, forS_ - boundaryS);
  if (forS < config_.walk.stepS) return false;
  auto plan = std::make_unique<walk::WalkPlan>(slowerWhereTooFast([&](double share) {
    return walk::planWalkOn(config_.walkBody(), config_.walk, *b, requestOf(change, share, forS));
  }));
  entry["from_walk_s"] = boundaryS;
  entry["walk"] = walk::walkSummary(*plan);
  log_.push_back(entry);
  if (!plan->accepted) {
    ++refused_;
    spdlog::warn("walk: the change to ({}, {}, {}) is refused: {}", change.vxMps, change.vyMps,
                 change.omegaRadPerS, plan->message);
    return false;
  }
  offered_ = std::make_unique<Offer>();
  offered_->continuation = {current_->trajectory.get(), b->tick, plan->trajectory.get()};
  offered_->plan = std::move(plan);
  offered_->change = change;
  offered_->renewal = renewal;
  offered_->endsAtS = boundaryS + forS;
  ++offers_;
  handover_.store(&offered_->continuation);
  return true;
}

void WalkSteering::afterTick(const motion::MotionModule& module,
                             motion::Requests& nextTick) noexcept {
  if (const motion::Continuation* c = handover_.exchange(nullptr)) nextTick.continuation = *c;
  const motion::Continuation& c = nextTick.continuation;
  if (c.with != nullptr && (module.playing() != c.from || module.playIndex() > c.at))
    nextTick.continuation = {};  // taken or missed: the planner may let go of `from`
  if (module.state() == motion::State::Playing) {
    walkTicks_.fetch_add(1);
    nextTick.play = nullptr;  // the first walk is under way: the planner may let go of it later
  }
  playIndex_.store(module.playIndex());
  playing_.store(module.playing());
}

bool WalkSteering::done(std::uint64_t playsCompleted) const noexcept {
  return walk() == nullptr || (finished_.load() && playsCompleted >= 1);
}

nlohmann::json WalkSteering::summary() const {
  return {{"for_s", forS_},
          {"changes_asked", changes_.size()},
          {"continuations",
           {{"offered", offers_}, {"taken", taken_}, {"missed", missed_}, {"refused", refused_}}},
          {"walked_s", walkTimeS()},
          {"planned_odometry",
           current_ ? nlohmann::json{current_->odometry().x, current_->odometry().y,
                                     current_->odometry().yaw * 180.0 / std::numbers::pi}
                    : nlohmann::json(nullptr)},
          {"log", log_}};
}

}  // namespace naokick::app

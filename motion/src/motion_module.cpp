#include "naokick/motion/motion_module.hpp"

#include <algorithm>
#include <cmath>

namespace naokick::motion {

std::string_view stateName(State s) {
  switch (s) {
    case State::Limp:
      return "limp";
    case State::StandingUp:
      return "standing-up";
    case State::Standing:
      return "standing";
    case State::Playing:
      return "playing";
    case State::SittingDown:
      return "sitting-down";
    case State::Releasing:
      return "releasing";
    case State::Holding:
      return "holding";
    case State::FallSafe:
      return "fall-safe";
    case State::Done:
      return "done";
  }
  return "?";
}

std::string_view faultName(Fault f) {
  switch (f) {
    case Fault::None:
      return "none";
    case Fault::TickThrew:
      return "tick-threw";
    case Fault::EncodeFailed:
      return "encode-failed";
  }
  return "?";
}

namespace {

template <typename T>
void copyToDouble(const lola::JointArray<float>& in, lola::JointArray<T>& out) {
  for (std::size_t i = 0; i < lola::kJointCount; ++i) out[i] = in[i];
}

}  // namespace

MotionModule::MotionModule(const model::Robot& robot, const MotionConfig& config)
    : robot_(robot),
      config_(config),
      safety_(robot.limits, config.safety),
      balance_(config.balance, robot.model),
      sag_(config.sag),
      plausibility_(robot.limits, config.plausibility, model::totalMassKg(robot.model)),
      limits_(config.robotLimits),
      fall_(config.fall) {
  // Even before the first frame the command is defined: limp, at the limits' safe centre.
  command_.stiffness.fill(0.0F);
  command_.position = safety_.lastPosition();
  command_.sonar = {true, true};
}

void MotionModule::resync(const lola::SensorFrame& sensors) {
  safety_.reset(sensors.position, sensors.stiffness);
  copyToDouble(sensors.position, position_);
  copyToDouble(sensors.stiffness, stiffness_);
  // Resume what was asked for, from where the robot is now.
  switch (state_) {
    case State::StandingUp:
    case State::Standing:
    case State::Playing:  // a trajectory is not resumed after a lost socket: stand up again
      playing_ = nullptr;
      startStandUp(sensors);
      break;
    case State::SittingDown:
    case State::Releasing:
    case State::Holding:  // the fault's hold is over: the robot moved, sit down from here
      startSitDown();
      break;
    case State::FallSafe:  // the robot is on the ground or in someone's hands: let go
      releaseHere();
      break;
    case State::Limp:
    case State::Done:
      break;
  }
  resyncPending_ = false;
}

void MotionModule::startStandUp(const lola::SensorFrame& sensors) {
  // From a plausible pose (judged before), inside the limits: a path through the joints' range.
  JointAngles from;
  JointStiffness stiffFrom;
  for (std::size_t i = 0; i < lola::kJointCount; ++i) {
    from[i] = std::clamp(static_cast<double>(sensors.position[i]), robot_.limits[i].minRad,
                         robot_.limits[i].maxRad);
    stiffFrom[i] = std::clamp(static_cast<double>(sensors.stiffness[i]), 0.0, 1.0);
  }
  position_ = from;
  stiffness_ = stiffFrom;
  if (limits_.criticalNow()) {  // too hot or too empty to stand: stay (or go) limp
    stopBySafety(limits_.batteryCriticalNow() ? SafetyStop::BatteryEmpty : SafetyStop::JointHot);
    if (state_ != State::Limp) releaseHere();
    return;
  }
  const StandConfig& s = config_.stand;
  motion_.start(from, s.postureRad, s.durationS, stiffFrom, s.stiffness, s.stiffnessRampS,
                robot_.limits, config_.safety.speedFraction);
  if (pathTooLong(motion_.durationS())) {
    if (state_ != State::Limp) releaseHere();
    return;
  }
  state_ = State::StandingUp;
  armDeadline(std::max(motion_.durationS(), s.stiffnessRampS));
}

void MotionModule::startSitDown() {
  // From the pose and stiffness last commanded (through the filter: inside the limits): no jump,
  // and the legs stay stiff while sitting.
  for (std::size_t i = 0; i < lola::kJointCount; ++i)
    position_[i] = static_cast<double>(safety_.lastPosition()[i]);
  const SitConfig& s = config_.sit;
  const JointStiffness stiffFrom = stiffness_;
  JointStiffness stiffTo = config_.stand.stiffness;
  for (std::size_t i = 0; i < lola::kJointCount; ++i)
    stiffTo[i] = std::max(stiffTo[i], stiffFrom[i]);
  sitPath_.start(position_, s.waypointsRad, s.durationS, stiffFrom, stiffTo,
                 config_.stand.stiffnessRampS, robot_.limits, config_.safety.speedFraction);
  if (pathTooLong(sitPath_.durationS())) {
    releaseHere();
    return;
  }
  state_ = State::SittingDown;
  armDeadline(std::max(sitPath_.durationS(), config_.stand.stiffnessRampS));
}

void MotionModule::holdMeasured(const lola::SensorFrame& sensors) {
  copyToDouble(sensors.position, position_);
  stiffness_.fill(0.0);
}

void MotionModule::advance() {
  checkDeadline();
  switch (state_) {
    case State::StandingUp:
      motion_.step(position_, stiffness_);
      if (motion_.done()) state_ = State::Standing;
      break;
    case State::Standing:
      position_ = config_.stand.postureRad;
      break;
    case State::Playing:
      takeContinuation();
      position_ = (*playing_)[playIndex_++];
      if (playIndex_ == playing_->size()) {
        playing_ = nullptr;
        ++playsCompleted_;
        state_ = State::Standing;
      }
      break;
    case State::SittingDown:
      sitPath_.step(position_, stiffness_);
      if (sitPath_.done()) releaseHere();  // crouched: let go of the stiffness where it is
      break;
    case State::FallSafe:
      motion_.step(position_, stiffness_);
      if (motion_.done() && static_cast<double>(++fallHoldTicks_) * kCycleS >= config_.fall.holdS)
        releaseHere();
      break;
    case State::Releasing:
      motion_.step(position_, stiffness_);
      break;
    case State::Holding:
      // The last safe command, as the filter let it through; then down.
      for (std::size_t i = 0; i < lola::kJointCount; ++i)
        position_[i] = static_cast<double>(safety_.lastPosition()[i]);
      if (static_cast<double>(++holdTicks_) * kCycleS >= kFaultHoldS) startSitDown();
      break;
    case State::Limp:
    case State::Done:
      break;
  }
}

void MotionModule::noteContinuation(const Continuation& c) {
  const auto same = [&c](const Continuation& o) { return o.with == c.with && o.at == c.at; };
  if (c.with == nullptr || c.with == playing_ || same(pending_) || same(notJoining_)) return;
  if (c.from != playing_ || c.at < playIndex_ || c.at >= playing_->size() || c.with->empty())
    return;  // too late, or for another play: it goes on as it was
  const JointAngles& here = (*playing_)[c.at];
  const JointAngles& first = c.with->front();
  for (std::size_t i = 0; i < lola::kJointCount; ++i) {
    if (std::abs(here[i] - first[i]) > 1e-6) {
      ++continuationsNotJoining_;
      notJoining_ = c;  // judged once
      return;
    }
  }
  pending_ = c;
}

void MotionModule::takeContinuation() {
  if (pending_.with == nullptr || pending_.from != playing_ || playIndex_ != pending_.at) return;
  playing_ = pending_.with;  // lastPlayed_ stays the play asked for: it is not played again
  playIndex_ = 0;
  pending_ = {};
  ++continuationsTaken_;
  armDeadline(static_cast<double>(playing_->size()) * kCycleS);
}

void MotionModule::onFault(Fault fault) noexcept {
  if (fault_ == Fault::None) fault_ = fault;
  playing_ = nullptr;
  switch (state_) {
    case State::StandingUp:
    case State::Standing:
    case State::Playing:
      holdTicks_ = 0;
      state_ = State::Holding;
      break;
    case State::Limp:
      state_ = State::Done;  // nothing to hold: the robot is limp
      break;
    case State::SittingDown:
    case State::Releasing:
    case State::Holding:
    case State::FallSafe:
    case State::Done:
      break;
  }
}

bool MotionModule::released() const {
  const auto& s = safety_.lastStiffness();
  return std::all_of(s.begin(), s.end(), [](float v) { return v == 0.0F; });
}

void MotionModule::finalise() {
  for (std::size_t i = 0; i < lola::kJointCount; ++i) {
    command_.position[i] = static_cast<float>(position_[i]);
    command_.stiffness[i] = static_cast<float>(stiffness_[i]);
  }
  safety_.apply(command_);
  // Done only once a command of stiffness 0 everywhere has actually passed the filter.
  if (state_ == State::Releasing && motion_.done() && released()) state_ = State::Done;
  ++ticks_;
}

void MotionModule::handleRequests(const lola::SensorFrame& sensors, const Requests& requests) {
  const bool chestDown = sensors.touched(lola::Touch::ChestButton);
  const bool pressed = chestDown && !chestWasDown_;
  chestWasDown_ = chestDown;
  if (requests.stand && !standRequested_) {
    standRequested_ = true;
    if (state_ == State::Limp) startStandUp(sensors);
  }

  switch (state_) {
    case State::Limp:
      if (requests.stop) {
        state_ = State::Done;  // already limp: nothing to undo
      } else if (pressed) {
        startStandUp(sensors);
      }
      break;
    case State::StandingUp:
    case State::Standing:
    case State::Playing:
      if (pressed || requests.stop) {
        playing_ = nullptr;
        startSitDown();
      } else if (state_ == State::Standing && requests.play != nullptr &&
                 requests.play != lastPlayed_ && !requests.play->empty()) {
        playing_ = requests.play;
        lastPlayed_ = requests.play;
        playIndex_ = 0;
        state_ = State::Playing;
        pending_ = {};
        armDeadline(static_cast<double>(playing_->size()) * kCycleS);
      } else if (state_ == State::Playing) {
        noteContinuation(requests.continuation);
      }
      break;
    case State::SittingDown:
    case State::Releasing:
    case State::Holding:
    case State::FallSafe:
    case State::Done:
      break;
  }
}

const lola::ActuatorFrame& MotionModule::tick(const lola::SensorFrame& sensors,
                                              const Requests& requests) {
  if (resyncPending_) plausibility_.forget();  // the robot may have moved meanwhile
  const PlausibilityFault implausible = plausibility_.judge(sensors);
  if (!implausible.ok()) {
    // Never a target: the frame is treated as one that failed to decode.
    ++stats_.implausibleFrames;
    ++stats_.implausibleByField[static_cast<std::size_t>(implausible.field)];
    stats_.lastImplausible = implausible;
    return repeatLastCommand(requests);
  }
  faultyInARow_ = 0;
  if (resyncPending_) resync(sensors);
  guardRobot(sensors);
  handleRequests(sensors, requests);

  balance_.observe(sensors);
  if (state_ == State::Limp || state_ == State::Done) {
    holdMeasured(sensors);
  } else {
    // The support of the pose advance() is about to play, before it may finish the play.
    const bool plays = state_ == State::Playing && playing_ != nullptr;
    const Support support = plays ? playing_->support(playIndex_) : Support::Both;
    // A play without the stance balance (a walk, walk.yaml) lets its corrections go.
    const Support balanced = plays && !playing_->balanced() ? Support::Both : support;
    sag_.observe(sensors, support, balance_.imuLive());
    advance();
    balance_.apply(position_, balanced, sensors, plannedZmpAnswered());
    sag_.apply(position_, support);
  }
  finalise();
  return command_;
}

std::optional<Eigen::Vector2d> MotionModule::plannedZmpAnswered() const {
  if (state_ != State::Playing || playing_ == nullptr) return std::nullopt;
  const auto latency = static_cast<std::size_t>(config_.sag.latencyFrames);
  if (playIndex_ < latency) return std::nullopt;
  return playing_->zmpInSupportSole(playIndex_ - latency);
}

const lola::ActuatorFrame& MotionModule::tickWithoutSensors(const Requests& requests) {
  plausibility_.skipped();
  return repeatLastCommand(requests);
}

const lola::ActuatorFrame& MotionModule::repeatLastCommand(const Requests& requests) {
  ++faultyInARow_;
  const bool active =
      state_ == State::StandingUp || state_ == State::Standing || state_ == State::Playing;
  const bool lost = faultyInARow_ >= config_.safety.lostFramesLimp;
  if (active && (lost || requests.stop)) {
    if (lost) stopBySafety(SafetyStop::LostFrames);
    playing_ = nullptr;  // without sensors, finish nothing ambitious: sit down from here
    startSitDown();
  }
  if (state_ == State::Limp && requests.stop) state_ = State::Done;
  if (state_ != State::Limp && state_ != State::Done) {
    advance();
    sag_.apply(position_, Support::Both);  // nothing measured: let the correction go
  }
  finalise();
  return command_;
}

const lola::ActuatorFrame& MotionModule::releaseLastSafeCommand() noexcept {
  if (fault_ == Fault::None) fault_ = Fault::TickThrew;
  command_.position = safety_.lastPosition();
  command_.stiffness.fill(0.0F);
  safety_.apply(command_);  // lets the stiffness down no faster than its rate
  if (released()) state_ = State::Done;
  return command_;
}

bool MotionModule::joinsStand(const JointTrajectory& t, double toleranceRad) const {
  if (t.empty()) return false;
  for (std::size_t i = 0; i < lola::kJointCount; ++i) {
    if (std::abs(t.front()[i] - config_.stand.postureRad[i]) > toleranceRad) return false;
    if (std::abs(t.back()[i] - config_.stand.postureRad[i]) > toleranceRad) return false;
  }
  return true;
}

}  // namespace naokick::motion

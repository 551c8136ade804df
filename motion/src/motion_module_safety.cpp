// MotionModule's own safety stops: the robot's limits, a fall, motion deadlines (docs/safety.md).

#include <algorithm>
#include <cmath>

#include "naokick/motion/motion_module.hpp"

namespace naokick::motion {

std::string_view safetyStopName(SafetyStop s) {
  switch (s) {
    case SafetyStop::None:
      return "none";
    case SafetyStop::LostFrames:
      return "lost-frames";
    case SafetyStop::MotionTooLong:
      return "motion-too-long";
    case SafetyStop::MotionDeadline:
      return "motion-deadline";
    case SafetyStop::JointHot:
      return "joint-hot";
    case SafetyStop::BatteryEmpty:
      return "battery-empty";
    case SafetyStop::Fall:
      return "fall";
  }
  return "?";
}

void MotionModule::stopBySafety(SafetyStop why) {
  if (stats_.stop == SafetyStop::None) stats_.stop = why;
}

void MotionModule::armDeadline(double plannedS) {
  stateTicks_ = 0;
  deadlineTicks_ =
      static_cast<std::uint64_t>(std::ceil((plannedS + config_.deadline.marginS) / kCycleS));
}

bool MotionModule::pathTooLong(double durationS) {
  if (durationS <= config_.deadline.maxPathS) return false;
  ++stats_.deadlineFaults;
  stopBySafety(SafetyStop::MotionTooLong);
  return true;
}

void MotionModule::checkDeadline() {
  const bool moving = state_ == State::StandingUp || state_ == State::Playing ||
                      state_ == State::SittingDown || state_ == State::FallSafe;
  if (!moving || ++stateTicks_ <= deadlineTicks_) return;
  ++stats_.deadlineFaults;
  stopBySafety(SafetyStop::MotionDeadline);
  if (state_ == State::StandingUp || state_ == State::Playing) {
    playing_ = nullptr;
    startSitDown();
  } else {
    releaseHere();  // the sit-down (or the fall's pose) is what failed: let go where it is
  }
}

void MotionModule::releaseHere() {
  const JointStiffness zero{};
  motion_.start(position_, position_, 0.0, stiffness_, zero, config_.sit.stiffnessReleaseS,
                robot_.limits, config_.safety.speedFraction);
  state_ = State::Releasing;
}

void MotionModule::startFallSafe() {
  playing_ = nullptr;
  for (std::size_t i = 0; i < lola::kJointCount; ++i)
    position_[i] = static_cast<double>(safety_.lastPosition()[i]);
  JointAngles pose;
  JointStiffness stiffness;
  fallSafePose(config_.fall, fall_.forward(), position_, pose, stiffness);
  // As fast as the joints may move, the stiffness as fast as its rate allows (the filter's).
  const double rampS = 1.0 / config_.safety.stiffnessRatePerS;
  motion_.start(position_, pose, 0.0, stiffness_, stiffness, rampS, robot_.limits,
                config_.safety.speedFraction);
  if (pathTooLong(motion_.durationS())) {
    releaseHere();
    return;
  }
  fallHoldTicks_ = 0;
  state_ = State::FallSafe;
  armDeadline(std::max(motion_.durationS(), rampS) + config_.fall.holdS);
}

void MotionModule::guardRobot(const lola::SensorFrame& sensors) {
  limits_.observe(sensors);
  const bool fell = fall_.observe(sensors);
  const bool moving = state_ == State::StandingUp || state_ == State::Standing ||
                      state_ == State::Playing || state_ == State::SittingDown ||
                      state_ == State::Holding;
  if (!moving) return;
  // A fall is judged only where the torso should be upright: a NAO sitting leans 57° (the real
  // robot's frame in NaoTH's Lola.h, our fixture), so standing up and sitting down lean past
  // any fall threshold on their way.
  const bool upright = state_ == State::Standing || state_ == State::Playing;
  if (fell && upright) {
    ++stats_.falls;
    stopBySafety(SafetyStop::Fall);
    startFallSafe();
    return;
  }
  const bool sitting = state_ == State::SittingDown || state_ == State::Holding;
  if (limits_.critical() && !sitting) {
    stopBySafety(limits_.battery() == LimitLevel::Critical ? SafetyStop::BatteryEmpty
                                                           : SafetyStop::JointHot);
    playing_ = nullptr;
    startSitDown();
  }
}

}  // namespace naokick::motion

#include "naokick/fakelola/echo_body.hpp"

#include <algorithm>

#include "naokick/fakelola/cycle.hpp"

namespace naokick::fakelola {

EchoBody::EchoBody(const config::JointLimits& limits, const lola::JointArray<float>& start)
    : limits_(limits) {
  for (std::size_t i = 0; i < lola::kJointCount; ++i) {
    position_[i] = std::clamp(start[i], static_cast<float>(limits_[i].minRad),
                              static_cast<float>(limits_[i].maxRad));
  }
  latest_.position = position_;  // stiffness 0: nothing moves until a client says so
  pending_.fill(latest_);
}

void EchoBody::command(const lola::ActuatorFrame& reply, std::uint16_t keyMask) {
  latest_.merge(reply, keyMask);
}

void EchoBody::step() {
  // The newest command goes in where the oldest was; the oldest left is now two steps old,
  // i.e. the command that followed the reply to the frame three frames before this one.
  pending_[oldest_] = latest_;
  oldest_ = (oldest_ + 1) % pending_.size();
  const JointCommand& cmd = effective();
  for (std::size_t i = 0; i < lola::kJointCount; ++i) {
    if (!(cmd.stiffness[i] > 0.0F)) continue;  // limp (or NaN, which never gets here): stays put
    const config::JointLimit& l = limits_[i];
    const double target = std::clamp(static_cast<double>(cmd.position[i]), l.minRad, l.maxRad);
    const double maxStep = l.speedRadPerS * kCycleSeconds;
    const double delta = std::clamp(target - position_[i], -maxStep, maxStep);
    position_[i] = static_cast<float>(position_[i] + delta);
  }
}

}  // namespace naokick::fakelola

#include "naokick/fakelola/echo_body.hpp"

#include <algorithm>

#include "naokick/fakelola/clock.hpp"

namespace naokick::fakelola {

namespace {

lola::JointArray<float> clampedToLimits(const model::JointLimits& limits,
                                        const lola::JointArray<float>& q) {
  lola::JointArray<float> c{};
  for (std::size_t i = 0; i < lola::kJointCount; ++i) {
    c[i] = std::clamp(q[i], static_cast<float>(limits[i].minRad),
                      static_cast<float>(limits[i].maxRad));
  }
  return c;
}

// Stiffness 0 at `position`: nothing moves until a client says so.
JointCommand limpAt(const lola::JointArray<float>& position) {
  JointCommand c{};
  c.position = position;
  return c;
}

}  // namespace

EchoBody::EchoBody(const model::JointLimits& limits, const lola::JointArray<float>& start)
    : limits_(limits),
      position_(clampedToLimits(limits, start)),
      delay_(kCommandDelayFrames, limpAt(position_)) {}

void EchoBody::command(const lola::ActuatorFrame& reply, std::uint16_t keyMask) {
  delay_.command(reply, keyMask);
}

void EchoBody::step() {
  const JointCommand& cmd = delay_.step();
  for (std::size_t i = 0; i < lola::kJointCount; ++i) {
    if (!(cmd.stiffness[i] > 0.0F)) continue;  // limp (or NaN, which never gets here): stays put
    const model::JointLimit& l = limits_[i];
    const double target = std::clamp(static_cast<double>(cmd.position[i]), l.minRad, l.maxRad);
    const double maxStep = l.speedRadPerS * kCycleS;
    const double delta = std::clamp(target - position_[i], -maxStep, maxStep);
    position_[i] = static_cast<float>(position_[i] + delta);
  }
}

}  // namespace naokick::fakelola

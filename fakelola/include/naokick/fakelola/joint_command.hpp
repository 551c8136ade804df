#pragma once
// The Position and Stiffness a client has commanded so far. LoLA takes partial maps: a reply
// that lacks a key leaves that key's previous command in force.

#include <cstdint>

#include "naokick/lola/frames.hpp"
#include "naokick/lola/joints.hpp"

namespace naokick::fakelola {

struct JointCommand {
  lola::JointArray<float> position;   // rad
  lola::JointArray<float> stiffness;  // 0–1

  /// Takes Position and Stiffness from `reply` where `keyMask` (DecodeResult::keyMask) says
  /// they were present; the other keys are LEDs and sonar, which fakelola does not model.
  void merge(const lola::ActuatorFrame& reply, std::uint16_t keyMask);
  friend bool operator==(const JointCommand&, const JointCommand&) = default;
};

}  // namespace naokick::fakelola

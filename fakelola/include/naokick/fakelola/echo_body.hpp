#pragma once
// A kinematic stand-in for the NAO's body. Each joint with stiffness > 0 moves toward its
// commanded position at no more than its motor's no-load speed; with stiffness 0 it stays where
// it is (no gravity, no falling: fakelola has no dynamics). A command reaches the motors three
// frames late, as on LoLA (≈36 ms, HULKs/hulk#38): the reply to frame n first shows in frame n+3.

#include <cstdint>

#include "naokick/fakelola/command_delay.hpp"
#include "naokick/fakelola/joint_command.hpp"
#include "naokick/lola/frames.hpp"
#include "naokick/model/joint_limits.hpp"

namespace naokick::fakelola {

class EchoBody {
 public:
  /// Starts at `start` clamped to the limits, with stiffness 0 commanded.
  EchoBody(const model::JointLimits& limits, const lola::JointArray<float>& start);

  /// A valid reply arrived (to the frame last produced). Merged into the newest command.
  void command(const lola::ActuatorFrame& reply, std::uint16_t keyMask);
  /// Advances one 12 ms frame; call once before producing each sensor frame. The command as
  /// it stood three frames ago becomes effective and the joints move one step toward it.
  void step();

  /// Measured Position (rad) after the last step().
  const lola::JointArray<float>& position() const { return position_; }
  /// Measured Stiffness: the effective (delayed) commanded stiffness.
  const lola::JointArray<float>& stiffness() const { return delay_.effective().stiffness; }
  /// The newest command, not yet delayed.
  const JointCommand& latestCommand() const { return delay_.latest(); }

 private:
  model::JointLimits limits_;
  lola::JointArray<float> position_;
  CommandDelay delay_;
};

}  // namespace naokick::fakelola

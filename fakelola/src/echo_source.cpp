#include "naokick/fakelola/echo_source.hpp"

#include "naokick/fakelola/sitting_pose.hpp"

namespace naokick::fakelola {

EchoSource::EchoSource(const model::JointLimits& limits, ChestPresses presses)
    : body_(limits, sittingPosition()),
      presses_(std::move(presses)),
      frame_(standingStillTemplate()) {
  frame_.position = body_.position();
  frame_.stiffness = body_.stiffness();
}

std::span<const char> EchoSource::nextFrame(std::uint64_t frame) {
  body_.step();
  frame_.position = body_.position();
  frame_.stiffness = body_.stiffness();
  frame_.touch[static_cast<std::size_t>(lola::Touch::ChestButton)] = presses_.value(frame);
  if (!lola::encodeSensor(frame_, buffer_))
    return {};  // cannot happen: a sensor frame is 896 bytes
  return buffer_.bytes();
}

void EchoSource::command(const lola::ActuatorFrame& reply, std::uint16_t keyMask) {
  body_.command(reply, keyMask);
}

}  // namespace naokick::fakelola

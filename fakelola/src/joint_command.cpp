#include "naokick/fakelola/joint_command.hpp"

#include "naokick/lola/decode.hpp"

namespace naokick::fakelola {

void JointCommand::merge(const lola::ActuatorFrame& reply, std::uint16_t keyMask) {
  if (keyMask & lola::keyBit(lola::ActuatorKey::Position)) position = reply.position;
  if (keyMask & lola::keyBit(lola::ActuatorKey::Stiffness)) stiffness = reply.stiffness;
}

}  // namespace naokick::fakelola

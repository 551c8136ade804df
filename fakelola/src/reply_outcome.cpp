#include "naokick/fakelola/reply_outcome.hpp"

namespace naokick::fakelola {

std::string_view outcomeName(ReplyOutcome o) {
  switch (o) {
    case ReplyOutcome::Valid:
      return "valid";
    case ReplyOutcome::WrongType:
      return "wrong_type";
    case ReplyOutcome::WrongLength:
      return "wrong_length";
    case ReplyOutcome::UnknownKey:
      return "unknown_key";
    case ReplyOutcome::NaN:
      return "nan";
    case ReplyOutcome::OutOfLimits:
      return "out_of_limits";
    case ReplyOutcome::Malformed:
      return "malformed";
    case ReplyOutcome::Count:
      break;
  }
  return "malformed";
}

ReplyOutcome outcomeOf(lola::DecodeFault fault) {
  using lola::DecodeFault;
  switch (fault) {
    case DecodeFault::None:
      return ReplyOutcome::Valid;
    case DecodeFault::WrongType:
      return ReplyOutcome::WrongType;
    case DecodeFault::WrongLength:
      return ReplyOutcome::WrongLength;
    case DecodeFault::UnknownKey:
      return ReplyOutcome::UnknownKey;
    case DecodeFault::NonFinite:
      return ReplyOutcome::NaN;
    default:
      return ReplyOutcome::Malformed;
  }
}

ReplyOutcome classifyReply(const lola::DecodeResult& result, const lola::ActuatorFrame& frame,
                           const model::JointLimits& limits) {
  const ReplyOutcome o = outcomeOf(result.fault);
  if (o != ReplyOutcome::Valid) return o;
  if ((result.keyMask & lola::keyBit(lola::ActuatorKey::Position)) == 0) return o;
  return firstOutOfLimits(frame.position, limits) ? ReplyOutcome::OutOfLimits : o;
}

std::optional<lola::Joint> firstOutOfLimits(const lola::JointArray<float>& position,
                                            const model::JointLimits& limits) {
  for (std::size_t i = 0; i < lola::kJointCount; ++i) {
    const float q = position[i];
    if (q < static_cast<float>(limits[i].minRad) || q > static_cast<float>(limits[i].maxRad)) {
      return static_cast<lola::Joint>(i);
    }
  }
  return std::nullopt;
}

}  // namespace naokick::fakelola

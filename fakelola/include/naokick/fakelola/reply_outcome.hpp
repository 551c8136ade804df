#pragma once
// How fakelola judges one actuator frame from the client.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

#include "naokick/lola/decode.hpp"
#include "naokick/lola/frames.hpp"
#include "naokick/model/joint_limits.hpp"

namespace naokick::fakelola {

enum class ReplyOutcome : std::uint8_t {
  Valid,
  WrongType,    // an int or float64 where a float32 belongs (LoLA crashes on these)
  WrongLength,  // an array of the wrong length
  UnknownKey,   // a key LoLA does not know
  NaN,          // NaN or ±inf
  OutOfLimits,  // a Position outside the joint limits (only when Position was sent)
  Malformed,    // everything else: not msgpack, not a map, duplicate key, too large, …
  Count
};
inline constexpr std::size_t kReplyOutcomeCount = static_cast<std::size_t>(ReplyOutcome::Count);

/// The report's name: "valid", "wrong_type", "wrong_length", "unknown_key", "nan",
/// "out_of_limits", "malformed".
std::string_view outcomeName(ReplyOutcome o);

/// Maps a decode fault to an outcome; DecodeFault::None gives Valid.
ReplyOutcome outcomeOf(lola::DecodeFault fault);

/// The first joint whose Position lies outside its limits (compared in float32), if any.
std::optional<lola::Joint> firstOutOfLimits(const lola::JointArray<float>& position,
                                            const model::JointLimits& limits);

/// The whole judgement of a framed reply: the decode's fault, then (for a clean decode that
/// carried Position) the joint limits. Limits are compared in float32, the type on the wire,
/// so a client that clamps in double and rounds to float is not flagged.
ReplyOutcome classifyReply(const lola::DecodeResult& result, const lola::ActuatorFrame& frame,
                           const model::JointLimits& limits);

}  // namespace naokick::fakelola

// Fuzz target: lola::FrameDecoder::decodeActuator (what fakelola reads the module's commands
// with) against the msgpack object-API oracle, and every accepted frame through encodeActuator
// with the same keys and back.

#include <cstddef>
#include <cstdint>

#include "frame_compare.hpp"
#include "naokick/lola/encode.hpp"

using namespace naokick;

namespace {

/// Keys absent from the input must leave the frame as it was: start from values no input has.
lola::ActuatorFrame sentinelFrame() {
  lola::ActuatorFrame f;
  f.position.fill(-7.25F);
  f.stiffness.fill(-7.25F);
  for (auto* a : {&f.chest, &f.lFoot, &f.rFoot}) a->fill(-7.25F);
  for (auto* a : {&f.lEar, &f.rEar}) a->fill(-7.25F);
  for (auto* a : {&f.lEye, &f.rEye}) a->fill(-7.25F);
  f.skull.fill(-7.25F);
  f.sonar = {true, false};
  return f;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static lola::FrameDecoder decoder;
  static const lola::ActuatorFrame sentinel = sentinelFrame();
  const auto bytes = fuzz::asChars(data, size);
  lola::ActuatorFrame decoded = sentinel;
  lola::ActuatorFrame expected = sentinel;
  const lola::DecodeResult r = decoder.decodeActuator(bytes, decoded);
  const fuzz::OracleResult o = fuzz::oracleDecodeActuator(bytes, expected);
  fuzz::checkVerdict(r, o, size);
  if (!r.ok()) return 0;
  fuzz::check(fuzz::sameFrame(decoded, expected), "decoder and oracle decode different values");

  static lola::FrameBuffer encoded;
  fuzz::check(lola::encodeActuator(decoded, encoded, r.keyMask),
              "an accepted actuator frame does not encode");
  lola::ActuatorFrame again = sentinel;
  const lola::DecodeResult back = decoder.decodeActuator(encoded.bytes(), again);
  fuzz::check(back.ok() && back.consumed == encoded.size(), "an encoded actuator frame is refused");
  fuzz::check(back.keyMask == r.keyMask, "encode then decode changes the keys present");
  fuzz::check(fuzz::sameFrame(decoded, again), "encode then decode changes an actuator frame");
  return 0;
}

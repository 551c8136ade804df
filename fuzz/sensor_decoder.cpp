// Fuzz target: lola::FrameDecoder::decodeSensor against the msgpack object-API oracle, and
// every accepted frame through encodeSensor and back.

#include <cstddef>
#include <cstdint>

#include "frame_compare.hpp"
#include "naokick/lola/encode.hpp"

using namespace naokick;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static lola::FrameDecoder decoder;
  const auto bytes = fuzz::asChars(data, size);
  lola::SensorFrame decoded;
  lola::SensorFrame expected;
  const lola::DecodeResult r = decoder.decodeSensor(bytes, decoded);
  const fuzz::OracleResult o = fuzz::oracleDecodeSensor(bytes, expected);
  fuzz::checkVerdict(r, o, size);
  if (!r.ok()) return 0;
  fuzz::check(fuzz::sameFrame(decoded, expected), "decoder and oracle decode different values");

  static lola::FrameBuffer encoded;
  fuzz::check(lola::encodeSensor(decoded, encoded), "an accepted sensor frame does not encode");
  lola::SensorFrame again;
  const lola::DecodeResult back = decoder.decodeSensor(encoded.bytes(), again);
  fuzz::check(back.ok() && back.consumed == encoded.size(), "an encoded sensor frame is refused");
  fuzz::check(fuzz::sameFrame(decoded, again), "encode then decode changes a sensor frame");
  return 0;
}

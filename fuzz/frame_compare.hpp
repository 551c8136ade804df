#pragma once
// Bit-exact comparison of decoded frames, and of lola::FrameDecoder's verdict with the oracle's
// (msgpack_oracle.hpp). Shared by the decoder and frame reader targets.

#include "fuzz_check.hpp"
#include "msgpack_oracle.hpp"
#include "naokick/lola/decode.hpp"
#include "naokick/lola/frames.hpp"

namespace naokick::fuzz {

/// Every member, bit for bit (member-wise: padding between members is not compared).
inline bool sameFrame(const lola::SensorFrame& a, const lola::SensorFrame& b) {
  bool strings = true;
  for (std::size_t i = 0; i < a.robotConfig.size(); ++i) {
    strings = strings && a.robotConfig[i].view() == b.robotConfig[i].view();
  }
  return strings && sameBits(a.position, b.position) && sameBits(a.stiffness, b.stiffness) &&
         sameBits(a.temperature, b.temperature) && sameBits(a.current, b.current) &&
         sameBits(a.status, b.status) && sameBits(a.accelerometer, b.accelerometer) &&
         sameBits(a.gyroscope, b.gyroscope) && sameBits(a.angles, b.angles) &&
         sameBits(a.battery, b.battery) && sameBits(a.fsr, b.fsr) && sameBits(a.touch, b.touch) &&
         sameBits(a.sonar, b.sonar);
}

inline bool sameFrame(const lola::ActuatorFrame& a, const lola::ActuatorFrame& b) {
  return sameBits(a.position, b.position) && sameBits(a.stiffness, b.stiffness) &&
         sameBits(a.chest, b.chest) && sameBits(a.lFoot, b.lFoot) && sameBits(a.rFoot, b.rFoot) &&
         sameBits(a.lEar, b.lEar) && sameBits(a.rEar, b.rEar) && sameBits(a.lEye, b.lEye) &&
         sameBits(a.rEye, b.rEye) && sameBits(a.skull, b.skull) && sameBits(a.sonar, b.sonar);
}

/// The decoder and the oracle agree on accept/reject, on where the frame ends, on the keys seen
/// and (for an unframed input) on why it is unframed. Values are compared by the caller.
inline void checkVerdict(const lola::DecodeResult& r, const OracleResult& o, std::size_t size) {
  using lola::DecodeFault;
  const bool unframedFault = r.fault == DecodeFault::Incomplete ||
                             r.fault == DecodeFault::TooLarge || r.fault == DecodeFault::Malformed;
  check(r.framed() != unframedFault, "a fault that leaves the frame's end unknown has consumed");
  switch (o.outcome) {
    case OracleOutcome::Accepted:
      check(r.ok(), "decoder rejects a frame the oracle accepts");
      check(r.consumed == o.consumed, "decoder and oracle disagree on the frame's length");
      check(r.keyMask == o.keyMask, "decoder and oracle disagree on the keys present");
      check(r.skippedKeys == o.skippedKeys, "decoder and oracle disagree on skipped keys");
      return;
    case OracleOutcome::Rejected:
      check(!r.ok(), "decoder accepts a frame the oracle rejects");
      check(r.framed() && r.consumed == o.consumed, "a rejected frame's length differs");
      return;
    case OracleOutcome::Incomplete:
      check(r.fault == DecodeFault::Incomplete, "oracle: incomplete, decoder: not");
      return;
    case OracleOutcome::TooLarge:
      check(r.fault == DecodeFault::TooLarge, "oracle: too large, decoder: not");
      return;
    case OracleOutcome::Malformed:
      check(r.fault == DecodeFault::Malformed, "oracle: malformed, decoder: not");
      return;
    case OracleOutcome::Unframed:
      check(r.fault == DecodeFault::Malformed ||
                r.fault == (size >= lola::kMaxFrameBytes ? DecodeFault::TooLarge
                                                         : DecodeFault::Incomplete),
            "a container longer than the input, but the decoder frames it");
      return;
  }
}

}  // namespace naokick::fuzz

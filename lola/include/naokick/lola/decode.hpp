#pragma once
// Strict, allocation-free decoding of LoLA frames by key name.
//
// A decode looks at the front of a byte buffer that may hold less than a frame (short reads)
// or more (several queued frames). It says how many bytes the first frame took, and either
// fills the frame or names the key and the fault. Frame contents are only trusted when ok().

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "naokick/lola/frames.hpp"

namespace naokick::lola {

enum class DecodeFault : std::uint8_t {
  None,
  Incomplete,     // the buffer ends before the frame does: read more
  Malformed,      // not msgpack at all; where the frame ends is unknown
  TooLarge,       // no complete frame within kMaxFrameBytes
  NotAMap,        // the frame is not a msgpack map
  NonStringKey,   // a map key that is not a string
  UnknownKey,     // a key this frame type does not have (actuator frames only)
  DuplicateKey,   // a key seen twice
  MissingKey,     // a required key is absent
  WrongType,      // e.g. an int or a float64 where a float32 belongs, or a scalar where an array
                  // belongs
  WrongLength,    // an array of the wrong length
  NonFinite,      // NaN or ±inf in a float field
  OutOfRange,     // an int outside its range (Status is 0–3)
  StringTooLong,  // a RobotConfig string longer than FixedString holds
};

std::string_view faultName(DecodeFault f);

struct DecodeResult {
  DecodeFault fault = DecodeFault::None;
  std::size_t consumed = 0;       // bytes the frame took (0 for Incomplete, Malformed, TooLarge)
  FixedString key;                // the key at fault, if any
  std::uint32_t element = 0;      // the array index at fault, where there is one
  std::uint32_t skippedKeys = 0;  // unknown keys ignored in a sensor frame
  std::uint16_t keyMask = 0;      // which of the frame type's keys were present (bit per key)

  bool ok() const { return fault == DecodeFault::None; }
  /// The frame's end is known: its bytes can be dropped and the next frame looked at.
  bool framed() const { return consumed > 0; }
  /// A message for people; not real-time safe (allocates).
  std::string describe() const;
};

/// Decodes frames. Holds the parser's stack so a decode allocates nothing; one per thread.
class FrameDecoder {
 public:
  FrameDecoder();
  ~FrameDecoder();
  FrameDecoder(const FrameDecoder&) = delete;
  FrameDecoder& operator=(const FrameDecoder&) = delete;

  /// Real-time safe. All 13 keys are required; unknown keys are skipped and counted (a newer
  /// LoLA may add keys), everything else that is off is a fault.
  DecodeResult decodeSensor(std::span<const char> bytes, SensorFrame& out);
  /// Real-time safe. Any subset of the 11 keys is accepted (LoLA takes partial maps); keys
  /// absent from the map leave `out` untouched. Unknown keys are a fault.
  DecodeResult decodeActuator(std::span<const char> bytes, ActuatorFrame& out);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The bit of `keyMask` for an actuator key.
constexpr std::uint16_t keyBit(ActuatorKey k) {
  return static_cast<std::uint16_t>(1U << static_cast<unsigned>(k));
}

}  // namespace naokick::lola

#pragma once
// An independent decoder of LoLA frames, the fuzz targets' oracle: msgpack-c's object API
// (msgpack::unpack into a msgpack::object) and a walk over the map, written from the contract
// in lola/decode.hpp and not from lola/src/decode.cpp. Slow and allocating; for fuzzing only.

#include <cstddef>
#include <cstdint>
#include <span>

#include "naokick/lola/frames.hpp"

namespace naokick::fuzz {

enum class OracleOutcome : std::uint8_t {
  Accepted,    // a complete frame that follows the contract
  Rejected,    // a complete msgpack value that breaks it (consumed is known)
  Incomplete,  // the bytes end before the value does (fewer than kMaxFrameBytes of them)
  TooLarge,    // no complete value within the first kMaxFrameBytes bytes
  Malformed,   // not msgpack
  Unframed,    // a container claims more elements than there are bytes: Incomplete, TooLarge
               // or Malformed, depending on bytes the object API does not look at
};

struct OracleResult {
  OracleOutcome outcome = OracleOutcome::Malformed;
  std::size_t consumed = 0;       // for Accepted and Rejected
  std::uint16_t keyMask = 0;      // for Accepted: bit i for the i-th key of the frame type
  std::uint32_t skippedKeys = 0;  // for Accepted sensor frames
};

/// Sensor contract: all 13 keys, each once; unknown keys skipped and counted; float32 finite
/// numbers, Status ints 0–3, RobotConfig strings of at most FixedString::kCapacity.
OracleResult oracleDecodeSensor(std::span<const char> bytes, lola::SensorFrame& out);
/// Actuator contract: any subset of the 11 keys, each once; unknown keys rejected; float32
/// finite numbers, Sonar bools. Keys absent leave `out` untouched.
OracleResult oracleDecodeActuator(std::span<const char> bytes, lola::ActuatorFrame& out);

}  // namespace naokick::fuzz

#pragma once
// Encoding of LoLA frames into a caller's fixed buffer. Every number goes out as msgpack
// float32 (0xca), 0.0 and 1.0 included: msgpack-c ≥ 4.1.2 packs integral floats as ints, and
// LoLA crashes on an int where a float belongs. Status goes out as positive fixints, Sonar
// commands as bools, RobotConfig as strings, like a real robot and real clients.

#include <array>
#include <cstddef>
#include <span>

#include "naokick/lola/frames.hpp"

namespace naokick::lola {

/// A byte buffer of fixed capacity; writes past the end are dropped and flagged.
/// Satisfies msgpack-c's packer stream interface (write(const char*, size_t)).
class FrameBuffer {
 public:
  void clear() {
    size_ = 0;
    overflow_ = false;
  }
  void write(const char* data, std::size_t n);
  void put(char c) { write(&c, 1); }

  std::span<const char> bytes() const { return {bytes_.data(), size_}; }
  std::size_t size() const { return size_; }
  bool overflowed() const { return overflow_; }

 private:
  std::array<char, kMaxFrameBytes> bytes_{};
  std::size_t size_ = 0;
  bool overflow_ = false;
};

/// Which actuator keys to send; all of them by default.
using ActuatorKeyMask = std::uint16_t;
inline constexpr ActuatorKeyMask kAllActuatorKeys = (1U << kActuatorKeyCount) - 1;

/// Real-time safe. Clears `out` and writes the frame; returns false if it did not fit.
/// Keys go out in the order of the fixture frame (Position, Stiffness, Chest, LEar, REar, LEye,
/// REye, LFoot, RFoot, Skull, Sonar).
bool encodeActuator(const ActuatorFrame& frame, FrameBuffer& out,
                    ActuatorKeyMask keys = kAllActuatorKeys);

/// Real-time safe. Writes a sensor frame the way a NAO v6 does (896 bytes with the usual
/// RobotConfig), keys in the order of the recorded fixture.
bool encodeSensor(const SensorFrame& frame, FrameBuffer& out);

}  // namespace naokick::lola

#pragma once
// Where the sensor frames come from: the echo body or a recorded log.

#include <cstdint>
#include <span>
#include <string_view>

#include "naokick/lola/frames.hpp"
#include "naokick/lola/joints.hpp"

namespace naokick::fakelola {

class SensorSource {
 public:
  virtual ~SensorSource() = default;
  /// The bytes of frame number `frame` (frames sent since the first client connected).
  /// Empty when the source has run out. The bytes stay valid until the next call.
  virtual std::span<const char> nextFrame(std::uint64_t frame) = 0;
  /// A valid reply arrived.
  virtual void command(const lola::ActuatorFrame& reply, std::uint16_t keyMask) = 0;
  /// The Position of the frame last produced.
  virtual lola::JointArray<float> measuredPosition() const = 0;
  /// The body and head ids the frames report (RobotConfig); a replayed log keeps its own.
  virtual void nameRobot(std::string_view bodyId, std::string_view headId) {
    (void)bodyId;
    (void)headId;
  }
};

}  // namespace naokick::fakelola

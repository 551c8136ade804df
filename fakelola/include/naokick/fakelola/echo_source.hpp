#pragma once
// Sensor frames from the kinematic EchoBody. The torso is modelled as always upright and still
// (Accelerometer (0, 0, −9.81), Gyroscope 0, Angles 0, the weight equally on both feet):
// fakelola has no kinematics yet, so whatever the legs do the torso does not tilt.

#include <vector>

#include "naokick/fakelola/chest_presses.hpp"
#include "naokick/fakelola/echo_body.hpp"
#include "naokick/fakelola/sensor_source.hpp"
#include "naokick/lola/encode.hpp"

namespace naokick::fakelola {

class EchoSource final : public SensorSource {
 public:
  EchoSource(const model::JointLimits& limits, ChestPresses presses);

  /// Real-time safe: steps the body and encodes the frame into a member buffer.
  std::span<const char> nextFrame(std::uint64_t frame) override;
  void command(const lola::ActuatorFrame& reply, std::uint16_t keyMask) override;
  lola::JointArray<float> measuredPosition() const override { return body_.position(); }
  void nameRobot(std::string_view bodyId, std::string_view headId) override {
    frame_.robotConfig[0].assign(bodyId);
    frame_.robotConfig[2].assign(headId);
  }

  const EchoBody& body() const { return body_; }
  /// The frame last produced, as values.
  const lola::SensorFrame& lastFrame() const { return frame_; }

 private:
  EchoBody body_;
  ChestPresses presses_;
  lola::SensorFrame frame_;
  lola::FrameBuffer buffer_;
};

}  // namespace naokick::fakelola

#include "naokick/lola/encode.hpp"

#include <bit>
#include <cstdint>
#include <cstring>
#include <msgpack.hpp>
#include <string_view>

namespace naokick::lola {

void FrameBuffer::write(const char* data, std::size_t n) {
  if (n > bytes_.size() - size_) {
    overflow_ = true;
    return;
  }
  std::memcpy(bytes_.data() + size_, data, n);
  size_ += n;
}

namespace {

using Packer = msgpack::packer<FrameBuffer>;

/// msgpack float32: 0xca and the IEEE-754 bits big-endian. Written by hand on purpose:
/// packer::pack_float would turn 0.0F into the int 0.
void putFloat32(FrameBuffer& out, float v) {
  const auto bits = std::bit_cast<std::uint32_t>(v);
  const char b[5] = {static_cast<char>(0xca), static_cast<char>(bits >> 24),
                     static_cast<char>(bits >> 16), static_cast<char>(bits >> 8),
                     static_cast<char>(bits)};
  out.write(b, sizeof b);
}

void putKey(Packer& p, std::string_view key) {
  p.pack_str(static_cast<std::uint32_t>(key.size()));
  p.pack_str_body(key.data(), static_cast<std::uint32_t>(key.size()));
}

void putFloats(Packer& p, FrameBuffer& out, std::string_view key, std::span<const float> values) {
  putKey(p, key);
  p.pack_array(static_cast<std::uint32_t>(values.size()));
  for (float v : values) putFloat32(out, v);
}

template <std::size_t N>
std::span<const float> span(const std::array<float, N>& a) {
  return {a.data(), N};
}
std::span<const float> span(const JointArray<float>& a) { return {a.data(), kJointCount}; }

}  // namespace

bool encodeActuator(const ActuatorFrame& f, FrameBuffer& out, ActuatorKeyMask keys) {
  out.clear();
  Packer p(out);
  p.pack_map(
      static_cast<std::uint32_t>(std::popcount(static_cast<unsigned>(keys & kAllActuatorKeys))));
  auto has = [keys](ActuatorKey k) { return (keys & (1U << static_cast<unsigned>(k))) != 0; };
  if (has(ActuatorKey::Position)) putFloats(p, out, "Position", span(f.position));
  if (has(ActuatorKey::Stiffness)) putFloats(p, out, "Stiffness", span(f.stiffness));
  if (has(ActuatorKey::Chest)) putFloats(p, out, "Chest", span(f.chest));
  if (has(ActuatorKey::LEar)) putFloats(p, out, "LEar", span(f.lEar));
  if (has(ActuatorKey::REar)) putFloats(p, out, "REar", span(f.rEar));
  if (has(ActuatorKey::LEye)) putFloats(p, out, "LEye", span(f.lEye));
  if (has(ActuatorKey::REye)) putFloats(p, out, "REye", span(f.rEye));
  if (has(ActuatorKey::LFoot)) putFloats(p, out, "LFoot", span(f.lFoot));
  if (has(ActuatorKey::RFoot)) putFloats(p, out, "RFoot", span(f.rFoot));
  if (has(ActuatorKey::Skull)) putFloats(p, out, "Skull", span(f.skull));
  if (has(ActuatorKey::Sonar)) {
    putKey(p, "Sonar");
    p.pack_array(2);
    for (bool b : f.sonar) b ? p.pack_true() : p.pack_false();
  }
  return !out.overflowed();
}

bool encodeSensor(const SensorFrame& f, FrameBuffer& out) {
  out.clear();
  Packer p(out);
  p.pack_map(13);
  putKey(p, "RobotConfig");
  p.pack_array(4);
  for (const FixedString& s : f.robotConfig) {
    p.pack_str(s.length);
    p.pack_str_body(s.chars.data(), s.length);
  }
  putFloats(p, out, "Accelerometer", span(f.accelerometer));
  putFloats(p, out, "Angles", span(f.angles));
  const std::array<float, 4> battery = {f.battery.charge, f.battery.status, f.battery.current,
                                        f.battery.temperature};
  putFloats(p, out, "Battery", span(battery));
  putFloats(p, out, "Current", span(f.current));
  putFloats(p, out, "FSR", span(f.fsr));
  putFloats(p, out, "Gyroscope", span(f.gyroscope));
  putFloats(p, out, "Position", span(f.position));
  putFloats(p, out, "Sonar", span(f.sonar));
  putFloats(p, out, "Stiffness", span(f.stiffness));
  putFloats(p, out, "Temperature", span(f.temperature));
  putFloats(p, out, "Touch", span(f.touch));
  putKey(p, "Status");
  p.pack_array(kJointCount);
  for (std::uint8_t s : f.status) p.pack_uint8(s);
  return !out.overflowed();
}

}  // namespace naokick::lola

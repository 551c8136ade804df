#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <random>

#include "fixtures.hpp"
#include "naokick/lola/decode.hpp"
#include "naokick/lola/encode.hpp"

namespace naokick::lola {
namespace {

using test::readBytes;
using test::readJson;

TEST(EncodeActuator, ZeroAndOneGoOutAsFloat32) {
  ActuatorFrame f;
  f.stiffness.fill(1.0F);  // position stays 0.0
  FrameBuffer out;
  ASSERT_TRUE(encodeActuator(f, out));
  EXPECT_EQ(out.size(), kActuatorFrameBytes);
  const std::string_view s(out.bytes().data(), out.size());
  // "Position", array16 of 25, then 0.0F as ca 00 00 00 00.
  const auto pos = s.find("\xa8Position");
  ASSERT_NE(pos, std::string_view::npos);
  const std::string_view afterKey = s.substr(pos + 9);
  EXPECT_EQ(afterKey.substr(0, 3), std::string_view("\xdc\x00\x19", 3));
  EXPECT_EQ(afterKey.substr(3, 5), std::string_view("\xca\x00\x00\x00\x00", 5));
  // "Stiffness": 1.0F as ca 3f 80 00 00.
  const auto stiff = s.find("\xa9Stiffness");
  ASSERT_NE(stiff, std::string_view::npos);
  EXPECT_EQ(s.substr(stiff + 10 + 3, 5), std::string_view("\xca\x3f\x80\x00\x00", 5));
  // The strict decoder takes only float32 where numbers belong: an int anywhere would fail it.
  FrameDecoder decoder;
  ActuatorFrame back;
  const DecodeResult r = decoder.decodeActuator(out.bytes(), back);
  ASSERT_TRUE(r.ok()) << r.describe();
  EXPECT_EQ(back, f);
}

TEST(EncodeActuator, AllKeysFixtureIsByteExact) {
  const auto expected = readBytes("lola-actuator-all-keys.msgpack");
  const auto json = readJson("lola-actuator-all-keys.json");
  ActuatorFrame f;
  auto fill = [&](auto& dst, const char* key) {
    for (std::size_t i = 0; i < dst.size(); ++i) dst[i] = json[key][i].get<float>();
  };
  fill(f.position, "Position");
  fill(f.stiffness, "Stiffness");
  fill(f.chest, "Chest");
  fill(f.lEar, "LEar");
  fill(f.rEar, "REar");
  fill(f.lEye, "LEye");
  fill(f.rEye, "REye");
  fill(f.lFoot, "LFoot");
  fill(f.rFoot, "RFoot");
  fill(f.skull, "Skull");
  f.sonar = {json["Sonar"][0].get<bool>(), json["Sonar"][1].get<bool>()};
  FrameBuffer out;
  ASSERT_TRUE(encodeActuator(f, out));
  ASSERT_EQ(out.size(), expected.size());
  EXPECT_EQ(0, std::memcmp(out.bytes().data(), expected.data(), expected.size()));
}

TEST(RoundTrip, RandomActuatorFramesSurviveExactly) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> any(-3.0F, 3.0F);
  FrameDecoder decoder;
  FrameBuffer out;
  for (int n = 0; n < 2000; ++n) {
    ActuatorFrame f;
    for (auto& v : f.position) v = any(rng);
    for (auto& v : f.stiffness) v = (n % 3 == 0) ? 1.0F : std::abs(any(rng)) / 3.0F;
    for (auto& v : f.lEye) v = std::abs(any(rng)) / 3.0F;
    f.sonar = {n % 2 == 0, n % 3 == 0};
    ASSERT_TRUE(encodeActuator(f, out));
    ActuatorFrame back;
    const DecodeResult r = decoder.decodeActuator(out.bytes(), back);
    ASSERT_TRUE(r.ok()) << r.describe();
    ASSERT_EQ(back, f);
  }
}

TEST(RoundTrip, RandomSensorFramesSurviveExactly) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> any(-20.0F, 20.0F);
  FrameDecoder decoder;
  FrameBuffer out;
  for (int n = 0; n < 2000; ++n) {
    SensorFrame f;
    for (auto& v : f.position) v = any(rng);
    for (auto& v : f.temperature) v = std::round(any(rng));  // integral floats must stay floats
    for (std::size_t i = 0; i < kJointCount; ++i)
      f.status[i] = static_cast<std::uint8_t>((n + i) % 4);
    for (auto& v : f.accelerometer) v = any(rng);
    for (auto& v : f.fsr) v = any(rng);
    f.touch[0] = (n % 2) ? 1.0F : 0.0F;
    f.battery = {0.5F, -32552.0F, any(rng), 3.0F};
    f.robotConfig[0].assign("P0000073A03S83I00011");
    f.robotConfig[1].assign("6.0.0");
    f.robotConfig[2].assign("P0000074A03S84F00006");
    f.robotConfig[3].assign("6.0.0");
    ASSERT_TRUE(encodeSensor(f, out));
    ASSERT_EQ(out.size(), kSensorFrameBytes);
    SensorFrame back;
    const DecodeResult r = decoder.decodeSensor(out.bytes(), back);
    ASSERT_TRUE(r.ok()) << r.describe();
    ASSERT_EQ(back, f);
  }
}

}  // namespace
}  // namespace naokick::lola

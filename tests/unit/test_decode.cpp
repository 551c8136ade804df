#include <gtest/gtest.h>

#include <cstring>
#include <functional>
#include <msgpack.hpp>

#include "fixtures.hpp"
#include "naokick/lola/decode.hpp"
#include "naokick/lola/encode.hpp"

namespace naokick::lola {
namespace {

using test::readBytes;
using test::readJson;

template <typename Array>
void expectFloats(const Array& actual, const nlohmann::json& expected) {
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t i = 0; i < actual.size(); ++i) {
    EXPECT_FLOAT_EQ(actual[i], expected[i].get<float>()) << "index " << i;
  }
}

TEST(DecodeSensor, ByteExactFixtureFrame) {
  const auto bytes = readBytes("lola-sensor-sitting.msgpack");
  const auto json = readJson("lola-sensor-sitting.json");
  ASSERT_EQ(bytes.size(), kSensorFrameBytes);

  FrameDecoder decoder;
  SensorFrame f;
  const DecodeResult r = decoder.decodeSensor(bytes, f);
  ASSERT_TRUE(r.ok()) << r.describe();
  EXPECT_EQ(r.consumed, kSensorFrameBytes);
  EXPECT_EQ(r.skippedKeys, 0U);

  expectFloats(f.position, json["Position"]);
  expectFloats(f.stiffness, json["Stiffness"]);
  expectFloats(f.temperature, json["Temperature"]);
  expectFloats(f.current, json["Current"]);
  expectFloats(f.accelerometer, json["Accelerometer"]);
  expectFloats(f.gyroscope, json["Gyroscope"]);
  expectFloats(f.angles, json["Angles"]);
  expectFloats(f.fsr, json["FSR"]);
  expectFloats(f.touch, json["Touch"]);
  expectFloats(f.sonar, json["Sonar"]);
  for (std::size_t i = 0; i < kJointCount; ++i)
    EXPECT_EQ(f.status[i], json["Status"][i].get<int>());
  // Battery: Charge, Status, Current, Temperature — Status at index 1, as robots send it.
  EXPECT_FLOAT_EQ(f.battery.charge, 0.99F);
  EXPECT_FLOAT_EQ(f.battery.status, -32552.0F);
  EXPECT_FLOAT_EQ(f.battery.current, 0.016F);
  EXPECT_FLOAT_EQ(f.battery.temperature, 3.6F);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(f.robotConfig[i].view(), json["RobotConfig"][i].get<std::string>());
  }
  EXPECT_FLOAT_EQ(f.position[Joint::LKneePitch], 2.13375F);
  EXPECT_FLOAT_EQ(f.accelerometer[2], -5.48939F);
}

TEST(DecodeSensor, ReencodingTheFixtureGivesTheSameBytes) {
  const auto bytes = readBytes("lola-sensor-sitting.msgpack");
  FrameDecoder decoder;
  SensorFrame f;
  ASSERT_TRUE(decoder.decodeSensor(bytes, f).ok());
  FrameBuffer out;
  ASSERT_TRUE(encodeSensor(f, out));
  ASSERT_EQ(out.size(), bytes.size());
  EXPECT_EQ(0, std::memcmp(out.bytes().data(), bytes.data(), bytes.size()));
}

TEST(DecodeSensor, ShortReadsAreIncompleteNotErrors) {
  const auto bytes = readBytes("lola-sensor-sitting.msgpack");
  FrameDecoder decoder;
  SensorFrame f;
  for (std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{100}, kSensorFrameBytes - 1}) {
    const DecodeResult r = decoder.decodeSensor(std::span(bytes.data(), n), f);
    EXPECT_EQ(r.fault, DecodeFault::Incomplete) << n << " bytes: " << r.describe();
    EXPECT_EQ(r.consumed, 0U);
  }
}

TEST(DecodeSensor, TwoQueuedFramesDecodeOneAtATime) {
  auto bytes = readBytes("lola-sensor-sitting.msgpack");
  const auto one = bytes;
  bytes.insert(bytes.end(), one.begin(), one.begin() + 10);  // the next frame has begun
  FrameDecoder decoder;
  SensorFrame f;
  const DecodeResult r = decoder.decodeSensor(bytes, f);
  ASSERT_TRUE(r.ok()) << r.describe();
  EXPECT_EQ(r.consumed, kSensorFrameBytes);
}

/// A sensor frame rebuilt from the fixture with one thing changed, encoded by hand with
/// msgpack-c so that the faults a real encoder could make are produced exactly.
class MalformedSensor : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(decoder.decodeSensor(readBytes("lola-sensor-sitting.msgpack"), good).ok());
  }
  DecodeResult decode(const std::vector<char>& bytes) {
    SensorFrame f;
    return decoder.decodeSensor(bytes, f);
  }
  FrameDecoder decoder;
  SensorFrame good;
};

/// Replaces the 5 bytes of the first float32 found after `key` with `replacement`.
std::vector<char> patchFirstFloat(std::vector<char> bytes, std::string_view key,
                                  const std::vector<char>& replacement) {
  const auto it = std::search(bytes.begin(), bytes.end(), key.begin(), key.end());
  EXPECT_NE(it, bytes.end());
  auto f = std::find(it, bytes.end(), static_cast<char>(0xca));
  const auto pos = f - bytes.begin();
  bytes.erase(f, f + 5);
  bytes.insert(bytes.begin() + pos, replacement.begin(), replacement.end());
  return bytes;
}

TEST_F(MalformedSensor, IntWhereFloat32BelongsNamesTheKey) {
  auto bytes = patchFirstFloat(readBytes("lola-sensor-sitting.msgpack"), "Accelerometer", {0x00});
  const DecodeResult r = decode(bytes);
  EXPECT_EQ(r.fault, DecodeFault::WrongType);
  EXPECT_EQ(r.key.view(), "Accelerometer");
  EXPECT_EQ(r.element, 0U);
  EXPECT_EQ(r.consumed, bytes.size()) << "a faulty frame is still framed, so the stream goes on";
  EXPECT_EQ(r.describe(), "wrong_type at key 'Accelerometer' element 0");
}

TEST_F(MalformedSensor, Float64WhereFloat32Belongs) {
  std::vector<char> f64 = {
      static_cast<char>(0xcb), 0x3f, static_cast<char>(0xf0), 0, 0, 0, 0, 0, 0};
  const DecodeResult r =
      decode(patchFirstFloat(readBytes("lola-sensor-sitting.msgpack"), "Gyroscope", f64));
  EXPECT_EQ(r.fault, DecodeFault::WrongType);
  EXPECT_EQ(r.key.view(), "Gyroscope");
}

TEST_F(MalformedSensor, NaNIsRejected) {
  std::vector<char> nan = {static_cast<char>(0xca), 0x7f, static_cast<char>(0xc0), 0, 0};
  const DecodeResult r =
      decode(patchFirstFloat(readBytes("lola-sensor-sitting.msgpack"), "Position", nan));
  EXPECT_EQ(r.fault, DecodeFault::NonFinite);
  EXPECT_EQ(r.key.view(), "Position");
}

TEST_F(MalformedSensor, TruncatedFrameIsIncompleteAndGarbageIsMalformed) {
  auto bytes = readBytes("lola-sensor-sitting.msgpack");
  bytes.resize(500);
  EXPECT_EQ(decode(bytes).fault, DecodeFault::Incomplete);
  std::vector<char> garbage(20, static_cast<char>(0xc1));  // 0xc1 is never used in msgpack
  EXPECT_EQ(decode(garbage).fault, DecodeFault::Malformed);
}

TEST_F(MalformedSensor, NotAMap) {
  std::vector<char> array = {static_cast<char>(0x92), 0x01, 0x02};
  EXPECT_EQ(decode(array).fault, DecodeFault::NotAMap);
}

/// Builds a sensor-like map with msgpack-c from a list of (key, writer) entries.
std::vector<char> buildMap(const std::function<void(msgpack::packer<msgpack::sbuffer>&)>& body,
                           std::uint32_t entries) {
  msgpack::sbuffer buf;
  msgpack::packer<msgpack::sbuffer> p(buf);
  p.pack_map(entries);
  body(p);
  return {buf.data(), buf.data() + buf.size()};
}

void packKey(msgpack::packer<msgpack::sbuffer>& p, std::string_view key) {
  p.pack_str(static_cast<std::uint32_t>(key.size()));
  p.pack_str_body(key.data(), static_cast<std::uint32_t>(key.size()));
}

TEST_F(MalformedSensor, MissingKeyIsNamed) {
  FrameBuffer full;
  ASSERT_TRUE(encodeSensor(good, full));
  // The same frame with Status dropped: rebuild the map with 12 entries.
  const std::string_view s(full.bytes().data(), full.size());
  const auto statusAt = s.find("\xa6Status");
  ASSERT_NE(statusAt, std::string_view::npos);
  std::vector<char> bytes(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(statusAt));
  bytes[0] = static_cast<char>(0x8c);  // fixmap of 12
  const DecodeResult r = decode(bytes);
  EXPECT_EQ(r.fault, DecodeFault::MissingKey);
  EXPECT_EQ(r.key.view(), "Status");
}

TEST_F(MalformedSensor, WrongLengthIsNamed) {
  auto bytes = buildMap(
      [](auto& p) {
        packKey(p, "Angles");
        p.pack_array(3);
        for (int i = 0; i < 3; ++i) p.pack_float(0.5F);
      },
      1);
  const DecodeResult r = decode(bytes);
  EXPECT_EQ(r.fault, DecodeFault::WrongLength);
  EXPECT_EQ(r.key.view(), "Angles");
  EXPECT_EQ(r.element, 3U);
}

TEST_F(MalformedSensor, DuplicateKeyAndScalarValueAndStatusRange) {
  auto dup = buildMap(
      [](auto& p) {
        for (int k = 0; k < 2; ++k) {
          packKey(p, "Angles");
          p.pack_array(2);
          p.pack_float(0.5F);
          p.pack_float(0.5F);
        }
      },
      2);
  EXPECT_EQ(decode(dup).fault, DecodeFault::DuplicateKey);

  auto scalar = buildMap(
      [](auto& p) {
        packKey(p, "Angles");
        p.pack_float(0.5F);
      },
      1);
  const DecodeResult r = decode(scalar);
  EXPECT_EQ(r.fault, DecodeFault::WrongType);
  EXPECT_EQ(r.key.view(), "Angles");

  auto status = buildMap(
      [](auto& p) {
        packKey(p, "Status");
        p.pack_array(25);
        for (int i = 0; i < 25; ++i) p.pack_uint8(i == 7 ? 9 : 0);
      },
      1);
  const DecodeResult s = decode(status);
  EXPECT_EQ(s.fault, DecodeFault::OutOfRange);
  EXPECT_EQ(s.element, 7U);
}

/// The good frame with its 25 Status values replaced by `encodings` (one msgpack int each).
std::vector<char> withStatusEncodings(const SensorFrame& good,
                                      const std::vector<std::vector<unsigned char>>& encodings) {
  FrameBuffer full;
  EXPECT_TRUE(encodeSensor(good, full));
  std::vector<char> bytes(full.bytes().begin(), full.bytes().end());
  const std::string_view key = "\xa6Status";
  auto at = std::search(bytes.begin(), bytes.end(), key.begin(), key.end()) + 7;
  EXPECT_EQ(static_cast<unsigned char>(*at), 0xdcU);  // array16 of 25, then 25 fixints
  at += 3;
  const auto pos = at - bytes.begin();
  bytes.erase(at, at + 25);
  std::vector<char> status;
  for (const auto& e : encodings) status.insert(status.end(), e.begin(), e.end());
  bytes.insert(bytes.begin() + pos, status.begin(), status.end());
  return bytes;
}

TEST_F(MalformedSensor, StatusSentAsSignedIntegersOfZeroToThreeIsAccepted) {
  std::vector<std::vector<unsigned char>> enc;
  for (int i = 0; i < 25; ++i) {
    const auto v = static_cast<unsigned char>(i % 4);
    switch (i % 4) {
      case 0:
        enc.push_back({0xd0, v});
        break;  // int8
      case 1:
        enc.push_back({0xd1, 0, v});
        break;  // int16
      case 2:
        enc.push_back({0xd2, 0, 0, 0, v});
        break;  // int32
      default:
        enc.push_back({0xd3, 0, 0, 0, 0, 0, 0, 0, v});
        break;  // int64
    }
  }
  const auto bytes = withStatusEncodings(good, enc);
  SensorFrame f;
  const DecodeResult r = decoder.decodeSensor(bytes, f);
  ASSERT_TRUE(r.ok()) << r.describe();
  for (std::size_t i = 0; i < kJointCount; ++i) EXPECT_EQ(f.status[i], i % 4) << "joint " << i;
}

TEST_F(MalformedSensor, SignedStatusThatIsNegativeOrAboveThreeIsOutOfRange) {
  std::vector<std::vector<unsigned char>> enc(25, std::vector<unsigned char>{0x00});
  enc[4] = {0xd0, 0xff};  // int8 -1
  const DecodeResult neg = decode(withStatusEncodings(good, enc));
  EXPECT_EQ(neg.fault, DecodeFault::OutOfRange);
  EXPECT_EQ(neg.key.view(), "Status");
  EXPECT_EQ(neg.element, 4U);
  EXPECT_EQ(neg.describe(), "out_of_range at key 'Status' element 4");
  enc[4] = {0x00};
  enc[9] = {0xd1, 0x00, 0x04};  // int16 4
  const DecodeResult big = decode(withStatusEncodings(good, enc));
  EXPECT_EQ(big.fault, DecodeFault::OutOfRange);
  EXPECT_EQ(big.element, 9U);
}

TEST_F(MalformedSensor, UnknownKeysInSensorFramesAreSkippedAndCounted) {
  FrameBuffer full;
  ASSERT_TRUE(encodeSensor(good, full));
  std::vector<char> bytes(full.bytes().begin(), full.bytes().end());
  bytes[0] = static_cast<char>(0x8e);  // fixmap of 14
  msgpack::sbuffer extra;
  msgpack::packer<msgpack::sbuffer> p(extra);
  packKey(p, "FutureKey");
  p.pack_array(2);
  p.pack_map(1);  // nested containers are walked over, not faults, for a skipped key
  p.pack_int(1);
  p.pack_int(2);
  p.pack_double(3.0);
  bytes.insert(bytes.end(), extra.data(), extra.data() + extra.size());
  SensorFrame f;
  const DecodeResult r = decoder.decodeSensor(bytes, f);
  ASSERT_TRUE(r.ok()) << r.describe();
  EXPECT_EQ(r.skippedKeys, 1U);
  EXPECT_EQ(r.consumed, bytes.size());
  EXPECT_EQ(f, good);
}

TEST(DecodeActuator, FixtureFrameAndPartialMaps) {
  const auto bytes = readBytes("lola-actuator-all-keys.msgpack");
  const auto json = readJson("lola-actuator-all-keys.json");
  FrameDecoder decoder;
  ActuatorFrame f;
  const DecodeResult r = decoder.decodeActuator(bytes, f);
  ASSERT_TRUE(r.ok()) << r.describe();
  EXPECT_EQ(r.keyMask, kAllActuatorKeys);
  expectFloats(f.chest, json["Chest"]);
  expectFloats(f.lEye, json["LEye"]);
  EXPECT_TRUE(f.sonar[0]);
  EXPECT_TRUE(f.sonar[1]);

  FrameBuffer partial;
  ActuatorFrame cmd;
  cmd.position[Joint::HeadYaw] = 0.25F;
  ASSERT_TRUE(
      encodeActuator(cmd, partial, keyBit(ActuatorKey::Position) | keyBit(ActuatorKey::Stiffness)));
  ActuatorFrame back;
  const DecodeResult pr = decoder.decodeActuator(partial.bytes(), back);
  ASSERT_TRUE(pr.ok()) << pr.describe();
  EXPECT_EQ(pr.keyMask, keyBit(ActuatorKey::Position) | keyBit(ActuatorKey::Stiffness));
  EXPECT_FLOAT_EQ(back.position[Joint::HeadYaw], 0.25F);
}

TEST(DecodeActuator, UnknownKeyAndIntInsteadOfFloatAreFaults) {
  FrameDecoder decoder;
  ActuatorFrame f;
  auto unknown = buildMap(
      [](auto& p) {
        packKey(p, "Positions");
        p.pack_array(0);
      },
      1);
  DecodeResult r = decoder.decodeActuator(unknown, f);
  EXPECT_EQ(r.fault, DecodeFault::UnknownKey);
  EXPECT_EQ(r.key.view(), "Positions");

  // What msgpack-c ≥ 4.1.2 does to 0.0F by default: an int on the wire.
  auto ints = buildMap(
      [](auto& p) {
        packKey(p, "Stiffness");
        p.pack_array(25);
        for (int i = 0; i < 25; ++i) p.pack_float(0.0F);
      },
      1);
  r = decoder.decodeActuator(ints, f);
  EXPECT_EQ(r.fault, DecodeFault::WrongType);
  EXPECT_EQ(r.key.view(), "Stiffness");
}

}  // namespace
}  // namespace naokick::lola

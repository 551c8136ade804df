#pragma once
// Sensor frames as bytes for the reader, client and frame-log tests: the fixture frame with a
// marker in Position[0], so that which frame was handed out (or recorded) can be told.

#include <gtest/gtest.h>

#include <vector>

#include "fixtures.hpp"
#include "naokick/lola/decode.hpp"
#include "naokick/lola/encode.hpp"

namespace naokick::test {

inline lola::SensorFrame fixtureFrame() {
  lola::FrameDecoder decoder;
  lola::SensorFrame f;
  EXPECT_TRUE(decoder.decodeSensor(readBytes("lola-sensor-sitting.msgpack"), f).ok());
  return f;
}

/// A valid sensor frame whose Position[0] is `marker`.
inline std::vector<char> markedFrame(float marker) {
  lola::SensorFrame f = fixtureFrame();
  f.position[0] = marker;
  lola::FrameBuffer out;
  EXPECT_TRUE(lola::encodeSensor(f, out));
  return {out.bytes().begin(), out.bytes().end()};
}

/// A framed but faulty sensor frame: a map whose only key is right but whose value is wrong.
inline std::vector<char> faultyFrame() {
  // {"Angles": [1.0 as float64, 0]}: wrong_type at Angles
  return {static_cast<char>(0x81),
          static_cast<char>(0xa6),
          'A',
          'n',
          'g',
          'l',
          'e',
          's',
          static_cast<char>(0x92),
          static_cast<char>(0xcb),
          0x3f,
          static_cast<char>(0xf0),
          0,
          0,
          0,
          0,
          0,
          0,
          0x00};
}

inline void append(std::vector<char>& to, const std::vector<char>& bytes) {
  to.insert(to.end(), bytes.begin(), bytes.end());
}

}  // namespace naokick::test

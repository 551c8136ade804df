// ReplaySource: the sensor records of a frame log, raw, in order; --loop or an end.

#include <gtest/gtest.h>

#include <filesystem>
#include <thread>

#include "fixtures.hpp"
#include "naokick/fakelola/replay_source.hpp"
#include "naokick/lola/frame_log.hpp"

namespace naokick::fakelola {
namespace {

using lola::Direction;
using lola::LogRecord;

std::vector<LogRecord> threeRecords() {
  auto sensor = test::readBytes("lola-sensor-sitting.msgpack");
  std::vector<LogRecord> records;
  records.push_back({0, Direction::Sensor, sensor});
  records.push_back({1, Direction::Actuator, test::readBytes("lola-actuator-all-keys.msgpack")});
  sensor[sensor.size() - 1] = 1;  // the last Status entry: a second, different frame
  records.push_back({2, Direction::Sensor, sensor});
  return records;
}

std::vector<char> asVector(std::span<const char> s) { return {s.begin(), s.end()}; }

TEST(ReplaySource, SendsTheSensorRecordsRawThenStops) {
  const auto records = threeRecords();
  ReplaySource source(records, /*loop=*/false);
  EXPECT_EQ(source.frameCount(), 2U);
  EXPECT_EQ(asVector(source.nextFrame(0)), records[0].bytes);
  EXPECT_EQ(asVector(source.nextFrame(1)), records[2].bytes);
  EXPECT_TRUE(source.nextFrame(2).empty());
  const auto json = test::readJson("lola-sensor-sitting.json");
  EXPECT_FLOAT_EQ(source.measuredPosition()[lola::Joint::LKneePitch],
                  json["Position"][10].get<float>());
}

TEST(ReplaySource, LoopsWhenAsked) {
  const auto records = threeRecords();
  ReplaySource source(records, /*loop=*/true);
  for (std::uint64_t n = 0; n < 7; ++n) {
    EXPECT_EQ(asVector(source.nextFrame(n)), records[n % 2 == 0 ? 0 : 2].bytes) << n;
  }
}

TEST(ReplaySource, ReadsAFrameLogFile) {
  const std::string path = ::testing::TempDir() + "fakelola-replay-test.log";
  const auto records = threeRecords();
  {
    lola::FrameLogWriter writer(path);
    for (const auto& r : records) writer.push(r.direction, r.bytes);
  }
  ReplaySource source(path, false);
  EXPECT_EQ(source.frameCount(), 2U);
  EXPECT_EQ(asVector(source.nextFrame(0)), records[0].bytes);
  std::filesystem::remove(path);
}

TEST(ReplaySource, ALogWithoutSensorFramesIsAnError) {
  const std::string path = ::testing::TempDir() + "fakelola-replay-empty.log";
  {
    lola::FrameLogWriter writer(path);
    writer.push(Direction::Actuator, test::readBytes("lola-actuator-all-keys.msgpack"));
  }
  EXPECT_THROW(ReplaySource(path, false), std::runtime_error);
  EXPECT_THROW(ReplaySource("/nonexistent/fakelola.log", false), std::runtime_error);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace naokick::fakelola

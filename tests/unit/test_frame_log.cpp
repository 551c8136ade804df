#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <functional>
#include <msgpack.hpp>

#include "frame_bytes.hpp"
#include "naokick/lola/frame_log.hpp"
#include "temp_dir.hpp"

namespace naokick::lola {
namespace {

void writeFile(const std::string& path, const std::vector<char>& bytes) {
  std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<long>(bytes.size()));
}

std::vector<char> readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no error)";
}

/// A log of three sensor records, one of each kind, and one actuator record.
std::string writeSampleLog(const test::TempDir& dir) {
  const std::string path = (dir / "sample.log").string();
  FrameLogWriter w(path);
  w.push(Direction::Sensor, test::markedFrame(1.0F));
  w.push(Direction::Actuator, test::faultyFrame());
  w.push(Direction::Sensor, test::markedFrame(2.0F), FrameKind::Stale);
  w.push(Direction::Sensor, test::faultyFrame(), FrameKind::Faulty);
  const RecorderCounts c = w.counts();
  EXPECT_EQ(c.sensor, (std::array<std::uint64_t, 3>{1, 1, 1}));
  EXPECT_EQ(c.actuator, 1U);
  return path;
}

TEST(FrameLog, KindsRoundTrip) {
  test::TempDir dir("framelog");
  const auto records = readFrameLog(writeSampleLog(dir));
  ASSERT_EQ(records.size(), 4U);
  EXPECT_EQ(records[0].kind, FrameKind::Answered);
  EXPECT_EQ(records[1].direction, Direction::Actuator);
  EXPECT_EQ(records[2].kind, FrameKind::Stale);
  EXPECT_EQ(records[2].bytes, test::markedFrame(2.0F));
  EXPECT_EQ(records[3].kind, FrameKind::Faulty);
}

TEST(FrameLog, VersionOneLogsStillRead) {
  test::TempDir dir("framelog");
  msgpack::sbuffer buf;
  msgpack::packer<msgpack::sbuffer> p(buf);
  p.pack(std::make_tuple(std::string(kFrameLogMagic), 1U, 7U));
  p.pack_array(3);
  p.pack(5U);
  p.pack(0U);
  p.pack_bin(2);
  p.pack_bin_body("ab", 2);
  const std::string path = (dir / "v1.log").string();
  writeFile(path, {buf.data(), buf.data() + buf.size()});
  const auto records = readFrameLog(path);
  ASSERT_EQ(records.size(), 1U);
  EXPECT_EQ(records[0].kind, FrameKind::Answered);
  EXPECT_EQ(records[0].bytes, (std::vector<char>{'a', 'b'}));
}

TEST(FrameLog, AHugeDeclaredLengthInTheHeaderIsAnErrorNotAnAllocation) {
  test::TempDir dir("framelog");
  const std::string path = (dir / "map32.log").string();
  writeFile(path, {static_cast<char>(0xdf), static_cast<char>(0xff), static_cast<char>(0xff),
                   static_cast<char>(0xff), static_cast<char>(0xff)});
  const std::string e = errorOf([&] { FrameLogReader r(path); });
  EXPECT_NE(e.find("is not a naokick frame log"), std::string::npos) << e;
  EXPECT_NE(e.find("beyond its limit"), std::string::npos) << e;
}

TEST(FrameLog, ABadLengthMidFileNamesTheOffsetInsteadOfEndingQuietly) {
  test::TempDir dir("framelog");
  const std::string path = writeSampleLog(dir);
  auto bytes = readFile(path);
  const std::size_t header = 1 + 18 + 1 + 9;  // array, str, version, uint64 time
  // The first record: array, time, direction 0, then bin16 of 896 bytes — claim 0xffff.
  const std::vector<char> binHeader = {0, static_cast<char>(0xc5), 0x03, static_cast<char>(0x80)};
  const auto found = std::search(bytes.begin() + static_cast<long>(header), bytes.end(),
                                 binHeader.begin(), binHeader.end());
  ASSERT_NE(found, bytes.end());
  const auto binAt = static_cast<std::size_t>(found - bytes.begin()) + 1;
  bytes[binAt + 1] = static_cast<char>(0xff);
  bytes[binAt + 2] = static_cast<char>(0xff);
  // And the file goes on for longer than any record, so this is no cut-short end.
  for (int k = 0; k < 4; ++k) test::append(bytes, test::markedFrame(3.0F));
  writeFile(path, bytes);
  const std::string e = errorOf([&] { readFrameLog(path); });
  EXPECT_NE(e.find("damaged at byte " + std::to_string(header)), std::string::npos) << e;

  // A bin32 beyond kMaxFrameBytes that the file could hold is refused by the limit.
  bytes[binAt] = static_cast<char>(0xc6);
  std::vector<char> bin32 = {0, 0, 0x10, 0};  // 4096 bytes
  bytes.insert(bytes.begin() + static_cast<long>(binAt + 1), bin32.begin(), bin32.end());
  bytes.erase(bytes.begin() + static_cast<long>(binAt + 5),
              bytes.begin() + static_cast<long>(binAt + 7));
  writeFile(path, bytes);
  const std::string e2 = errorOf([&] { readFrameLog(path); });
  EXPECT_NE(e2.find("damaged at byte " + std::to_string(header)), std::string::npos) << e2;
  EXPECT_NE(e2.find("beyond its limit"), std::string::npos) << e2;
}

TEST(FrameLog, ALogCutShortReadsItsCompleteRecordsAndSaysWhatWasLeft) {
  test::TempDir dir("framelog");
  const std::string path = writeSampleLog(dir);
  auto bytes = readFile(path);
  bytes.resize(bytes.size() - 5);
  writeFile(path, bytes);
  FrameLogReader r(path);
  int n = 0;
  while (r.next()) ++n;
  EXPECT_EQ(n, 3);
  EXPECT_GT(r.unreadBytes(), 0U);
  EXPECT_EQ(r.unreadOffset() + r.unreadBytes(), bytes.size());
}

}  // namespace
}  // namespace naokick::lola

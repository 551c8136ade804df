#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>

#include "frame_bytes.hpp"
#include "naokick/lola/frame_log.hpp"
#include "naokick/lola/frame_reader.hpp"
#include "temp_dir.hpp"

namespace naokick::lola {
namespace {

using test::append;
using test::markedFrame;

/// Feeds `bytes` to the reader as a socket would, `chunk` bytes per read (the last shorter),
/// calling takeNewest() after each read; counts what it says.
struct Feed {
  FrameReader reader;
  FrameDecoder decoder;
  SensorFrame out;
  int frames = 0;
  int faulty = 0;
  void push(const std::vector<char>& bytes, std::size_t chunk) {
    for (std::size_t at = 0; at < bytes.size();) {
      const std::span<char> w = reader.writable();
      ASSERT_FALSE(w.empty());
      const std::size_t n = std::min({chunk, w.size(), bytes.size() - at});
      std::memcpy(w.data(), bytes.data() + at, n);
      reader.commit(n);
      at += n;
      switch (reader.takeNewest(decoder, out)) {
        case TakeResult::Frame:
          ++frames;
          break;
        case TakeResult::FaultyFrame:
          ++faulty;
          break;
        case TakeResult::Nothing:
          break;
      }
    }
  }
};

std::vector<char> bytesOf(std::span<const char> s) { return {s.begin(), s.end()}; }

TEST(FrameReader, AValidAndAFaultyFrameInOneReadAnswerAndRecordTheValidOne) {
  test::TempDir dir("reader");
  const auto valid = markedFrame(0.25F);
  std::vector<char> burst = valid;
  append(burst, test::faultyFrame());
  {
    FrameLogWriter log((dir / "a.log").string());
    Feed f;
    f.reader.setRecorder(&log);
    f.push(burst, burst.size());
    EXPECT_EQ(f.frames, 1);
    EXPECT_EQ(f.faulty, 0);
    EXPECT_FLOAT_EQ(f.out.position[0], 0.25F);
    // The bytes for the Answered record are those decoded and answered, not the faulty ones.
    EXPECT_EQ(bytesOf(f.reader.lastFrameBytes()), valid);
    EXPECT_EQ(f.reader.stats().invalid, 1U);
  }
  const auto records = readFrameLog((dir / "a.log").string());
  ASSERT_EQ(records.size(), 1U);  // the reader records the faulty one; Answered is the loop's
  EXPECT_EQ(records[0].kind, FrameKind::Faulty);
  EXPECT_EQ(records[0].bytes, test::faultyFrame());
}

TEST(FrameReader, StaleFramesAreCountedAndRecordedAsStale) {
  test::TempDir dir("reader");
  std::vector<char> burst;
  for (int k = 1; k <= 3; ++k) append(burst, markedFrame(0.1F * static_cast<float>(k)));
  {
    FrameLogWriter log((dir / "s.log").string());
    Feed f;
    f.reader.setRecorder(&log);
    f.push(burst, burst.size());
    EXPECT_EQ(f.frames, 1);
    EXPECT_FLOAT_EQ(f.out.position[0], 0.3F);  // the newest
    EXPECT_EQ(f.reader.stats().dropped, 2U);
    EXPECT_EQ(log.counts().sensor[static_cast<int>(FrameKind::Stale)], 2U);
  }
  const auto records = readFrameLog((dir / "s.log").string());
  ASSERT_EQ(records.size(), 2U);
  EXPECT_EQ(records[0].kind, FrameKind::Stale);
  EXPECT_EQ(records[0].bytes, markedFrame(0.1F));
  EXPECT_EQ(records[1].bytes, markedFrame(0.2F));
}

TEST(FrameReader, BurstsLargerThanTheBufferLoseNoFrameAndNeverResync) {
  // 12 frames (10.7 KB) at once, read in as large pieces as the buffer takes.
  Feed f;
  for (int burst = 0; burst < 20; ++burst) {
    std::vector<char> bytes;
    for (int k = 0; k < 12; ++k) append(bytes, markedFrame(static_cast<float>(burst * 12 + k)));
    f.push(bytes, bytes.size());
    EXPECT_FLOAT_EQ(f.out.position[0], static_cast<float>(burst * 12 + 11)) << "burst " << burst;
  }
  EXPECT_EQ(f.reader.stats().resyncs, 0U);
  EXPECT_EQ(f.reader.stats().invalid, 0U);
  EXPECT_EQ(f.faulty, 0);
  EXPECT_EQ(f.reader.stats().frames + f.reader.stats().dropped, 240U);  // every frame accounted
}

/// The fixture frame with one more key whose value makes it `size` bytes long or more.
std::vector<char> oversizedFrame(std::size_t size) {
  auto bytes = markedFrame(9.0F);
  bytes[0] = static_cast<char>(0x8e);  // fixmap of 14: one unknown key more
  const std::string key = "\xa6Padded";
  bytes.insert(bytes.end(), key.begin(), key.end());
  bytes.push_back(static_cast<char>(0xdc));  // array16 of n nils
  const std::size_t n = size - bytes.size();
  bytes.push_back(static_cast<char>(n >> 8));
  bytes.push_back(static_cast<char>(n & 0xff));
  bytes.insert(bytes.end(), n, static_cast<char>(0xc0));
  return bytes;
}

TEST(FrameReader, AnOversizedFrameInOneByteReadsIsOneFaultThenTheNextFrameIsRead) {
  auto bytes = oversizedFrame(3 * kMaxFrameBytes);
  append(bytes, markedFrame(0.5F));
  Feed f;
  f.push(bytes, 1);
  EXPECT_EQ(f.faulty, 1) << "one faulty answer for the whole oversized frame";
  EXPECT_EQ(f.frames, 1);
  EXPECT_FLOAT_EQ(f.out.position[0], 0.5F);
  EXPECT_EQ(f.reader.stats().resyncs, 1U);
  EXPECT_EQ(f.reader.stats().invalid, 0U);
}

TEST(FrameReader, GarbageInRandomShortReadsIsSkippedToTheNextFrame) {
  std::mt19937 rng(19);
  for (int trial = 0; trial < 10; ++trial) {
    std::vector<char> bytes(3000);
    for (char& c : bytes) c = static_cast<char>(rng());
    for (int k = 0; k < 3; ++k) append(bytes, markedFrame(static_cast<float>(k)));
    Feed f;
    for (std::size_t at = 0; at < bytes.size();) {
      const std::size_t n = std::min<std::size_t>(1 + rng() % 700, bytes.size() - at);
      f.push({bytes.begin() + static_cast<long>(at), bytes.begin() + static_cast<long>(at + n)}, n);
      at += n;
    }
    EXPECT_LE(f.faulty, 1) << "trial " << trial;
    EXPECT_GE(f.frames, 1) << "trial " << trial;
    EXPECT_FLOAT_EQ(f.out.position[0], 2.0F) << "trial " << trial << ": the newest frame";
    EXPECT_EQ(f.reader.buffered(), 0U);
  }
}

/// Garbage, cut-off frames and whole frames in random order and random short reads, then two
/// whole frames: the newest is always handed out, and the buffer never fills.
TEST(FrameReader, RandomMixesOfGarbageAndCutOffFramesAlwaysEndOnTheNewestFrame) {
  std::mt19937 rng(7);
  const auto whole = markedFrame(1.0F);
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<char> bytes;
    for (int k = 0; k < 6; ++k) {
      switch (rng() % 3) {
        case 0: {
          std::vector<char> garbage(rng() % 3000);
          for (char& c : garbage) c = static_cast<char>(rng());
          append(bytes, garbage);
          break;
        }
        case 1:
          bytes.insert(bytes.end(), whole.begin(),
                       whole.begin() + static_cast<long>(rng() % whole.size()));
          break;
        default:
          append(bytes, whole);
      }
    }
    append(bytes, whole);
    append(bytes, markedFrame(2.0F));
    Feed f;
    for (std::size_t at = 0; at < bytes.size();) {
      const std::size_t n = std::min<std::size_t>(1 + rng() % 1500, bytes.size() - at);
      f.push({bytes.begin() + static_cast<long>(at), bytes.begin() + static_cast<long>(at + n)}, n);
      at += n;
    }
    EXPECT_FLOAT_EQ(f.out.position[0], 2.0F) << "trial " << trial;
    EXPECT_EQ(f.reader.stats().overflows, 0U);
    EXPECT_EQ(f.reader.buffered(), 0U);
  }
}

TEST(FrameReader, AFaultyFrameAloneIsAnsweredOnceAsFaulty) {
  Feed f;
  f.push(test::faultyFrame(), 5);
  EXPECT_EQ(f.faulty, 1);
  EXPECT_EQ(f.frames, 0);
  EXPECT_EQ(bytesOf(f.reader.lastFrameBytes()), test::faultyFrame());
  EXPECT_EQ(f.reader.stats().lastFault.fault, DecodeFault::WrongType);
}

}  // namespace
}  // namespace naokick::lola

// Fuzz target: lola::FrameReader fed the input in short reads, checked against its contract
// (frame_reader.hpp) without re-implementing its resynchronisation:
// - every frame handed out is a valid frame on its own: its bytes (lastFrameBytes) occur in the
//   stream and the oracle decodes them to exactly the frame handed out;
// - no valid frame is lost: when the stream is nothing but whole frames back to back (what the
//   seed corpus holds, and most of its mutations keep), each take hands out the newest complete
//   frame so far, every older one is counted stale, and nothing is counted as a fault;
// - never more frames out than could have come in; writable() is never empty.
//
// Input: byte 0 gives how many read-size bytes follow (1–16); each read-size byte b reads
// 1 + b*b/32 bytes (1–2033, mostly short) and, when b is odd, takes frames after that read.
// The sizes repeat; the rest of the input is the byte stream.

#include "naokick/lola/frame_reader.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

#include "frame_compare.hpp"

using namespace naokick;

namespace {

/// The stream cut into frames by the oracle alone: where each complete frame ends, and whether
/// the stream is clean (whole valid frames back to back, then at most an incomplete tail).
struct CleanStream {
  bool clean = true;
  std::vector<std::size_t> ends;          // end offset of each valid frame
  std::vector<lola::SensorFrame> frames;  // what each decodes to
};

/// A valid frame (by the decoder) starts at a map header strictly inside [from, to)? The
/// reader takes such a frame as where the stream really goes on (a cut-off frame before it),
/// so a stream with one is not clean in the contract's sense.
bool frameInside(std::span<const char> stream, std::size_t from, std::size_t to) {
  static lola::FrameDecoder decoder;
  lola::SensorFrame f;
  for (std::size_t p = from + 1; p < to; ++p) {
    const auto b = static_cast<std::uint8_t>(stream[p]);
    const bool map = (b & 0xF0U) == 0x80U || b == 0xDEU || b == 0xDFU;
    if (map && decoder.decodeSensor(stream.subspan(p), f).ok()) return true;
  }
  return false;
}

CleanStream cutIntoFrames(std::span<const char> stream) {
  CleanStream c;
  std::size_t at = 0;
  while (at < stream.size()) {
    lola::SensorFrame f;
    const fuzz::OracleResult o = fuzz::oracleDecodeSensor(stream.subspan(at), f);
    if (o.outcome == fuzz::OracleOutcome::Incomplete) break;  // the tail still arriving
    if (o.outcome != fuzz::OracleOutcome::Accepted || o.consumed == 0) {
      c.clean = false;
      return c;
    }
    if (frameInside(stream, at, at + o.consumed)) c.clean = false;
    at += o.consumed;
    c.ends.push_back(at);
    c.frames.push_back(f);
  }
  if (frameInside(stream, at, stream.size())) c.clean = false;
  return c;
}

bool occursIn(std::span<const char> stream, std::span<const char> bytes) {
  return std::search(stream.begin(), stream.end(), bytes.begin(), bytes.end()) != stream.end();
}

struct Take {
  lola::FrameReader& reader;
  lola::FrameDecoder& decoder;
  std::span<const char> stream;
  const CleanStream& cut;
  std::uint64_t handedOut = 0;
  std::size_t completeBefore = 0;  // clean streams: complete frames taken by the last take

  void operator()(std::size_t fed) {
    lola::SensorFrame out;
    out.sonar = {-1.0F, -1.0F};  // untouched unless a frame is handed out
    const lola::SensorFrame before = out;
    const lola::TakeResult got = reader.takeNewest(decoder, out);
    if (got != lola::TakeResult::Frame) {
      fuzz::check(fuzz::sameFrame(out, before), "no frame, but the output was written");
    } else {
      ++handedOut;
      const auto bytes = reader.lastFrameBytes();
      fuzz::check(occursIn(stream, bytes), "a frame handed out is not bytes of the stream");
      lola::SensorFrame direct;
      const fuzz::OracleResult o = fuzz::oracleDecodeSensor(bytes, direct);
      fuzz::check(o.outcome == fuzz::OracleOutcome::Accepted && o.consumed == bytes.size(),
                  "a frame handed out is not a valid frame on its own");
      fuzz::check(fuzz::sameFrame(out, direct), "a frame handed out differs from its bytes");
    }
    if (cut.clean) checkNothingLost(got, out, fed);
  }

  /// Clean streams: the newest complete frame is handed out and every older one is stale.
  void checkNothingLost(lola::TakeResult got, const lola::SensorFrame& out, std::size_t fed) {
    std::size_t complete = 0;
    while (complete < cut.ends.size() && cut.ends[complete] <= fed) ++complete;
    const lola::ReaderStats& s = reader.stats();
    fuzz::check(s.invalid == 0 && s.resyncs == 0, "a fault counted in a stream of valid frames");
    fuzz::check(s.frames + s.dropped == complete,
                "a valid frame was lost (not handed out, "
                "not counted stale)");
    if (complete > completeBefore) {
      fuzz::check(got == lola::TakeResult::Frame, "new frames came in, but none was handed out");
      fuzz::check(fuzz::sameFrame(out, cut.frames[complete - 1]),
                  "the frame handed out is not the newest");
    } else {
      fuzz::check(got == lola::TakeResult::Nothing, "no new frame, but something was handed out");
    }
    completeBefore = complete;
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::size_t sizeCount = std::min<std::size_t>((data[0] & 15U) + 1, size - 1);
  const std::span<const std::uint8_t> sizes(data + 1, sizeCount);
  const std::span<const std::uint8_t> stream(data + 1 + sizeCount, size - 1 - sizeCount);
  if (sizes.empty()) return 0;

  static lola::FrameDecoder decoder;
  const std::span<const char> bytes(reinterpret_cast<const char*>(stream.data()), stream.size());
  const CleanStream cut = cutIntoFrames(bytes);
  lola::FrameReader reader;
  Take take{reader, decoder, bytes, cut};
  std::size_t fed = 0;
  for (std::size_t i = 0; fed < stream.size(); ++i) {
    const std::uint8_t b = sizes[i % sizes.size()];
    const std::span<char> room = reader.writable();
    fuzz::check(!room.empty(), "writable() is empty");
    const std::size_t n =
        std::min({std::size_t{1} + b * b / 32U, room.size(), stream.size() - fed});
    std::memcpy(room.data(), stream.data() + fed, n);
    reader.commit(n);
    fed += n;
    if ((b & 1U) != 0) {
      take(fed);
    } else {
      reader.decode(decoder);  // the contract: decode() or takeNewest() after every commit()
    }
  }
  take(fed);
  // Every valid frame takes well over one byte per joint: a loose bound that needs no model.
  fuzz::check(take.handedOut <= stream.size() / lola::kJointCount,
              "more frames handed out than could have come in");
  return 0;
}

// Fuzz target: lola::FrameReader fed the input in short reads, checked against a model of its
// contract (frame_reader.hpp) kept beside it: the same bytes buffered, the same frames handed
// out, each of them what the oracle decodes from its bytes, never more frames than came in.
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

/// What FrameReader promises, written plainly: bytes in, complete frames out.
struct ReaderModel {
  std::vector<char> buffer;
  std::vector<char> lastBytes;
  std::vector<char> newestBytes;
  lola::ReaderStats stats;
  lola::FrameDecoder decoder;
  lola::SensorFrame scratch;

  lola::TakeResult take(lola::SensorFrame& out) {
    std::size_t start = 0;
    bool got = false;
    bool faulty = false;
    while (start < buffer.size()) {
      const std::span<const char> rest(buffer.data() + start, buffer.size() - start);
      const lola::DecodeResult r = decoder.decodeSensor(rest, scratch);
      if (r.fault == lola::DecodeFault::Incomplete) break;
      if (!r.framed()) {
        ++stats.resyncs;
        faulty = true;
        start = buffer.size();
        break;
      }
      lastBytes.assign(rest.begin(), rest.begin() + static_cast<std::ptrdiff_t>(r.consumed));
      start += r.consumed;
      if (!r.ok()) {
        ++stats.invalid;
        faulty = true;
        continue;
      }
      if (got) ++stats.dropped;
      got = true;
      out = scratch;
      newestBytes = lastBytes;
    }
    buffer.erase(buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(start));
    if (got) ++stats.frames;
    if (got) return lola::TakeResult::Frame;
    return faulty ? lola::TakeResult::FaultyFrame : lola::TakeResult::Nothing;
  }
};

void checkSame(const lola::FrameReader& reader, const ReaderModel& model) {
  const lola::ReaderStats& s = reader.stats();
  fuzz::check(s.frames == model.stats.frames && s.dropped == model.stats.dropped &&
                  s.invalid == model.stats.invalid && s.resyncs == model.stats.resyncs,
              "reader's counts differ from the model's");
  fuzz::check(reader.buffered() == model.buffer.size(), "reader buffers other bytes than came in");
  const auto last = reader.lastFrameBytes();
  fuzz::check(std::equal(last.begin(), last.end(), model.lastBytes.begin(), model.lastBytes.end()),
              "lastFrameBytes is not the last frame's bytes");
}

/// A frame handed out must be what the oracle decodes from that frame's bytes alone.
void checkHandedOut(const lola::SensorFrame& out, const std::vector<char>& bytes) {
  lola::SensorFrame direct;
  const fuzz::OracleResult o = fuzz::oracleDecodeSensor(bytes, direct);
  fuzz::check(o.outcome == fuzz::OracleOutcome::Accepted && o.consumed == bytes.size(),
              "a frame handed out is not a valid frame on its own");
  fuzz::check(fuzz::sameFrame(out, direct), "a frame handed out differs from its bytes decoded");
}

struct Take {
  lola::FrameReader& reader;
  ReaderModel& model;
  lola::FrameDecoder& decoder;
  std::uint64_t handedOut = 0;

  void operator()() {
    lola::SensorFrame out;
    lola::SensorFrame modelOut;
    out.sonar = {-1.0F, -1.0F};  // untouched unless a frame is handed out
    const lola::SensorFrame before = out;
    const lola::TakeResult got = reader.takeNewest(decoder, out);
    const lola::TakeResult expected = model.take(modelOut);
    fuzz::check(got == expected, "takeNewest's result differs from the model's");
    checkSame(reader, model);
    if (got != lola::TakeResult::Frame) {
      fuzz::check(fuzz::sameFrame(out, before), "no frame, but the output was written");
      return;
    }
    ++handedOut;
    fuzz::check(fuzz::sameFrame(out, modelOut), "reader hands out another frame than the model");
    checkHandedOut(out, model.newestBytes);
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
  lola::FrameReader reader;
  ReaderModel model;
  Take take{reader, model, decoder};
  std::size_t fed = 0;
  for (std::size_t i = 0; fed < stream.size(); ++i) {
    const std::uint8_t b = sizes[i % sizes.size()];
    const std::uint64_t resyncs = reader.stats().resyncs;
    const std::span<char> room = reader.writable();
    if (reader.stats().resyncs != resyncs) {  // a full buffer is thrown away
      ++model.stats.resyncs;
      model.buffer.clear();
    }
    fuzz::check(!room.empty(), "writable() is empty");
    const std::size_t n =
        std::min({std::size_t{1} + b * b / 32U, room.size(), stream.size() - fed});
    std::memcpy(room.data(), stream.data() + fed, n);
    reader.commit(n);
    model.buffer.insert(model.buffer.end(), stream.begin() + static_cast<std::ptrdiff_t>(fed),
                        stream.begin() + static_cast<std::ptrdiff_t>(fed + n));
    fed += n;
    if ((b & 1U) != 0) take();
  }
  take();
  // Every valid frame takes well over one byte per joint: a loose bound that needs no model.
  fuzz::check(take.handedOut <= stream.size() / lola::kJointCount,
              "more frames handed out than could have come in");
  return 0;
}

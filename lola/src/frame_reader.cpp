#include "naokick/lola/frame_reader.hpp"

#include <algorithm>
#include <cstring>

namespace naokick::lola {

std::span<char> FrameReader::writable() {
  if (size_ == buffer_.size()) {  // cannot happen with valid frames: takeNewest drains them
    ++stats_.resyncs;
    size_ = 0;
  }
  return {buffer_.data() + size_, buffer_.size() - size_};
}

void FrameReader::keepBytes(std::size_t start, std::size_t n) {
  lastSize_ = std::min(n, lastBytes_.size());
  std::memcpy(lastBytes_.data(), buffer_.data() + start, lastSize_);
}

TakeResult FrameReader::takeNewest(FrameDecoder& decoder, SensorFrame& out) {
  std::size_t start = 0;
  bool got = false;
  bool faulty = false;
  while (start < size_) {
    const DecodeResult r = decoder.decodeSensor({buffer_.data() + start, size_ - start}, scratch_);
    if (r.fault == DecodeFault::Incomplete) break;
    if (!r.framed()) {  // not msgpack, or an endless frame: nothing to resume from
      ++stats_.resyncs;
      stats_.lastFault = r;
      faulty = true;
      start = size_;
      break;
    }
    keepBytes(start, r.consumed);
    start += r.consumed;
    if (!r.ok()) {
      ++stats_.invalid;
      stats_.lastFault = r;
      faulty = true;
      continue;
    }
    if (got) ++stats_.dropped;
    out = scratch_;
    got = true;
  }
  if (start > 0) {
    std::memmove(buffer_.data(), buffer_.data() + start, size_ - start);
    size_ -= start;
  }
  if (got) {
    ++stats_.frames;
    return TakeResult::Frame;
  }
  return faulty ? TakeResult::FaultyFrame : TakeResult::Nothing;
}

}  // namespace naokick::lola

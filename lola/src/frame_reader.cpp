#include "naokick/lola/frame_reader.hpp"

#include <algorithm>
#include <cstring>

#include "naokick/lola/frame_log.hpp"

namespace naokick::lola {

namespace {

std::size_t copyInto(std::array<char, kMaxFrameBytes>& to, std::span<const char> bytes) {
  const std::size_t n = std::min(bytes.size(), to.size());
  std::memcpy(to.data(), bytes.data(), n);
  return n;
}

bool isStrHeader(unsigned char b) { return (b >= 0xa0 && b <= 0xbf) || (b >= 0xd9 && b <= 0xdb); }

}  // namespace

std::span<char> FrameReader::writable() {
  if (size_ == buffer_.size()) {  // only when decode() is not called after each commit()
    ++stats_.overflows;
    skip(0, size_);
  }
  return {buffer_.data() + size_, buffer_.size() - size_};
}

void FrameReader::clear() {
  flushSkipped();
  size_ = 0;
  hasNewest_ = false;
  faultPending_ = false;
  skipping_ = false;
}

/// The first index at or after `from` where a sensor frame may begin: a map header of at
/// least one entry followed by a string key. Where the bytes end too soon to tell, that index.
std::size_t FrameReader::plausibleStart(std::size_t from) const {
  const auto* b = reinterpret_cast<const unsigned char*>(buffer_.data());
  for (std::size_t i = from; i < size_; ++i) {
    std::size_t keyAt = 0;
    if (b[i] >= 0x81 && b[i] <= 0x8f) {
      keyAt = i + 1;
    } else if (b[i] == 0xde) {
      keyAt = i + 3;
    } else if (b[i] == 0xdf) {
      keyAt = i + 5;
    } else {
      continue;
    }
    if (keyAt >= size_ || isStrHeader(b[keyAt])) return i;
  }
  return size_;
}

/// Bytes [from, to) are not a frame: one fault for the whole run, its bytes recorded.
void FrameReader::skip(std::size_t from, std::size_t to) {
  for (std::size_t i = from; i < to;) {
    if (skippedSize_ == skipped_.size()) flushSkipped();
    const std::size_t n = std::min(to - i, skipped_.size() - skippedSize_);
    std::memcpy(skipped_.data() + skippedSize_, buffer_.data() + i, n);
    skippedSize_ += n;
    i += n;
  }
  stats_.skippedBytes += to - from;
}

void FrameReader::flushSkipped() {
  if (skippedSize_ == 0) return;
  if (recorder_ != nullptr)
    recorder_->push(Direction::Sensor, {skipped_.data(), skippedSize_}, FrameKind::Faulty);
  faultSize_ = copyInto(faultBytes_, {skipped_.data(), skippedSize_});
  skippedSize_ = 0;
}

void FrameReader::onValid(std::span<const char> bytes) {
  if (skipping_) flushSkipped();
  skipping_ = false;
  if (hasNewest_) {
    ++stats_.dropped;
    if (recorder_ != nullptr)
      recorder_->push(Direction::Sensor, {newestBytes_.data(), newestSize_}, FrameKind::Stale);
  }
  newest_ = scratch_;
  newestSize_ = copyInto(newestBytes_, bytes);
  hasNewest_ = true;
}

void FrameReader::onFaulty(const DecodeResult& r, std::span<const char> bytes) {
  ++stats_.invalid;
  stats_.lastFault = r;
  faultPending_ = true;
  faultSize_ = copyInto(faultBytes_, bytes);
  if (recorder_ != nullptr) recorder_->push(Direction::Sensor, bytes, FrameKind::Faulty);
}

/// The first plausible start in (from, to) where a valid frame decodes, or `to`. A cut-off
/// frame followed by a whole one parses as one long value that takes the whole one's bytes:
/// a valid frame inside it shows where the stream really goes on.
std::size_t FrameReader::validFrameWithin(FrameDecoder& decoder, std::size_t from, std::size_t to) {
  for (std::size_t p = plausibleStart(from + 1); p < to; p = plausibleStart(p + 1)) {
    if (decoder.decodeSensor({buffer_.data() + p, size_ - p}, scratch_).ok()) return p;
  }
  return to;
}

void FrameReader::decode(FrameDecoder& decoder) {
  std::size_t start = 0;
  while (start < size_) {
    if (skipping_) {
      const std::size_t next = plausibleStart(start);
      skip(start, next);
      start = next;
      if (start == size_) break;
    }
    const DecodeResult r = decoder.decodeSensor({buffer_.data() + start, size_ - start}, scratch_);
    // Still incomplete with more bytes than a robot's frame, or faulty: a valid frame may begin
    // inside. Then what comes before it was no frame. (Rare: only faults get here.)
    const bool suspect = r.fault == DecodeFault::Incomplete ? size_ - start > kSensorFrameBytes
                                                            : r.framed() && !r.ok();
    if (suspect) {
      const std::size_t to = r.framed() ? start + r.consumed : size_;
      const std::size_t valid = validFrameWithin(decoder, start, to);
      if (valid < to) {
        if (!skipping_) {
          ++stats_.resyncs;
          stats_.lastFault = r;
          faultPending_ = true;
          skipping_ = true;
        }
        skip(start, valid);
        start = valid;
        continue;
      }
    }
    if (r.fault == DecodeFault::Incomplete) break;
    // Not msgpack, no end within kMaxFrameBytes, or msgpack but not a map (garbage often is):
    // no frame starts here, look one byte on.
    if (!r.framed() || r.fault == DecodeFault::NotAMap) {
      if (!skipping_) {
        ++stats_.resyncs;
        stats_.lastFault = r;
        faultPending_ = true;
        skipping_ = true;
      }
      skip(start, start + 1);
      ++start;
      continue;
    }
    const std::span<const char> bytes{buffer_.data() + start, r.consumed};
    if (r.ok()) {
      onValid(bytes);
    } else if (skipping_) {
      skip(start, start + r.consumed);  // a false start inside the run: part of the same fault
    } else {
      onFaulty(r, bytes);
    }
    start += r.consumed;
  }
  if (start > 0) {
    std::memmove(buffer_.data(), buffer_.data() + start, size_ - start);
    size_ -= start;
  }
}

TakeResult FrameReader::takeNewest(FrameDecoder& decoder, SensorFrame& out) {
  decode(decoder);
  if (hasNewest_) {
    out = newest_;
    std::memcpy(lastBytes_.data(), newestBytes_.data(), newestSize_);
    lastSize_ = newestSize_;
    hasNewest_ = false;
    faultPending_ = false;  // older than (or in the same read as) a valid frame: not answered
    ++stats_.frames;
    return TakeResult::Frame;
  }
  if (!faultPending_) return TakeResult::Nothing;
  faultPending_ = false;
  std::memcpy(lastBytes_.data(), faultBytes_.data(), faultSize_);
  lastSize_ = faultSize_;
  return TakeResult::FaultyFrame;
}

}  // namespace naokick::lola

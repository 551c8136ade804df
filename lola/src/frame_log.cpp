#include "naokick/lola/frame_log.hpp"

#include <fmt/format.h>

#include <fstream>
#include <iterator>
#include <msgpack.hpp>
#include <stdexcept>

namespace naokick::lola {

namespace {

/// msgpack-c packer stream over a C FILE.
struct FileStream {
  std::FILE* file;
  void write(const char* data, std::size_t n) { std::fwrite(data, 1, n, file); }
};

}  // namespace

FrameLogWriter::FrameLogWriter(const std::string& path)
    : start_(std::chrono::steady_clock::now()),
      ring_(std::make_unique<boost::lockfree::spsc_queue<Slot, boost::lockfree::capacity<1024>>>()),
      staging_(std::make_unique<Slot>()) {
  file_ = std::fopen(path.c_str(), "wb");
  if (file_ == nullptr) throw std::runtime_error(fmt::format("cannot write frame log '{}'", path));
  FileStream out{file_};
  msgpack::packer<FileStream> p(out);
  p.pack_array(3);
  p.pack_str(static_cast<std::uint32_t>(kFrameLogMagic.size()));
  p.pack_str_body(kFrameLogMagic.data(), static_cast<std::uint32_t>(kFrameLogMagic.size()));
  p.pack_uint32(kFrameLogVersion);
  const auto unixNs = std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::system_clock::now().time_since_epoch());
  p.pack_uint64(static_cast<std::uint64_t>(unixNs.count()));
  thread_ = std::jthread([this] { drain(); });
}

FrameLogWriter::~FrameLogWriter() {
  stop_.store(true);
  if (thread_.joinable()) thread_.join();
  std::fclose(file_);
}

void FrameLogWriter::push(Direction direction, std::span<const char> bytes, FrameKind kind) {
  if (bytes.size() > kMaxFrameBytes) {
    dropped_.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  Slot& slot = *staging_;  // one producer: a member staging slot, copied into the ring
  slot.timeNs = static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                               std::chrono::steady_clock::now() - start_)
                                               .count());
  slot.direction = direction;
  slot.kind = direction == Direction::Actuator ? FrameKind::Answered : kind;
  slot.size = static_cast<std::uint16_t>(bytes.size());
  std::copy(bytes.begin(), bytes.end(), slot.bytes.begin());
  if (!ring_->push(slot)) {
    dropped_.fetch_add(1, std::memory_order_relaxed);
  } else if (direction == Direction::Actuator) {
    actuatorPushed_.fetch_add(1, std::memory_order_relaxed);
  } else {
    sensorPushed_[static_cast<std::size_t>(slot.kind)].fetch_add(1, std::memory_order_relaxed);
  }
}

RecorderCounts FrameLogWriter::counts() const {
  RecorderCounts c;
  for (std::size_t k = 0; k < kFrameKindCount; ++k)
    c.sensor[k] = sensorPushed_[k].load(std::memory_order_relaxed);
  c.actuator = actuatorPushed_.load(std::memory_order_relaxed);
  c.dropped = dropped();
  return c;
}

void FrameLogWriter::drain() {
  FileStream out{file_};
  msgpack::packer<FileStream> p(out);
  Slot slot;
  for (;;) {
    const bool stopping = stop_.load();
    bool any = false;
    while (ring_->pop(slot)) {
      any = true;
      const bool plain = slot.kind == FrameKind::Answered;  // the version-1 shape
      p.pack_array(plain ? 3 : 4);
      p.pack_uint64(slot.timeNs);
      p.pack_uint8(static_cast<std::uint8_t>(slot.direction));
      p.pack_bin(slot.size);
      p.pack_bin_body(slot.bytes.data(), slot.size);
      if (!plain) p.pack_uint8(static_cast<std::uint8_t>(slot.kind));
      written_.fetch_add(1, std::memory_order_relaxed);
    }
    if (any) std::fflush(file_);
    if (stopping) return;  // everything pushed before stop has been written
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

namespace {

// Every declared length is bounded before msgpack-c allocates for it: a header is an array of
// 3 with a short string, a record an array of 3 or 4 with one bin of at most kMaxFrameBytes.
const msgpack::unpack_limit kHeaderLimit(3, 0, 64, 0, 0, 2);
const msgpack::unpack_limit kRecordLimit(4, 0, 0, kMaxFrameBytes, 0, 2);

msgpack::object_handle unpackBounded(const std::vector<char>& data, std::size_t& offset,
                                     const msgpack::unpack_limit& limit) {
  return msgpack::unpack(data.data(), data.size(), offset, nullptr, nullptr, limit);
}

LogRecord recordFrom(const msgpack::object& o) {
  const auto& a = o.via.array;
  if (o.type != msgpack::type::ARRAY || (a.size != 3 && a.size != 4) ||
      a.ptr[2].type != msgpack::type::BIN) {
    throw std::runtime_error(
        "record is not [time, direction, bin] or [time, direction, bin, kind]");
  }
  LogRecord r;
  r.timeNs = a.ptr[0].as<std::uint64_t>();
  const auto dir = a.ptr[1].as<std::uint32_t>();
  if (dir > 1) throw std::runtime_error(fmt::format("direction {}", dir));
  r.direction = static_cast<Direction>(dir);
  const auto& bin = a.ptr[2].via.bin;
  r.bytes.assign(bin.ptr, bin.ptr + bin.size);
  if (a.size == 4) {
    const auto kind = a.ptr[3].as<std::uint32_t>();
    if (kind >= kFrameKindCount) throw std::runtime_error(fmt::format("kind {}", kind));
    r.kind = static_cast<FrameKind>(kind);
  }
  return r;
}

}  // namespace

FrameLogReader::FrameLogReader(const std::string& path) : path_(path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("cannot read frame log '{}'", path));
  data_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  try {
    msgpack::object_handle h = unpackBounded(data_, offset_, kHeaderLimit);
    const auto header = h.get().as<std::tuple<std::string, std::uint32_t, std::uint64_t>>();
    if (std::get<0>(header) != kFrameLogMagic) throw std::runtime_error("bad magic");
    version_ = std::get<1>(header);
    if (version_ < 1 || version_ > kFrameLogVersion) {
      throw std::runtime_error(
          fmt::format("version {} (this build reads 1 to {})", version_, kFrameLogVersion));
    }
    startUnixNs_ = std::get<2>(header);
  } catch (const msgpack::size_overflow& e) {
    throw std::runtime_error(fmt::format(
        "'{}' is not a naokick frame log: the header declares a length beyond its limit ({})", path,
        e.what()));
  } catch (const std::exception& e) {
    throw std::runtime_error(fmt::format("'{}' is not a naokick frame log: {}", path, e.what()));
  }
}

std::optional<LogRecord> FrameLogReader::next() {
  if (offset_ >= data_.size()) return std::nullopt;
  const std::size_t at = offset_;
  try {
    msgpack::object_handle h = unpackBounded(data_, offset_, kRecordLimit);
    return recordFrom(h.get());
  } catch (const msgpack::insufficient_bytes&) {
    // Cut short mid-write: the complete records stand, the rest is counted. More bytes left
    // than any record can take means a bad length in the middle, not a cut-short end.
    const std::size_t left = data_.size() - at;
    if (left > kMaxRecordBytes) {
      throw std::runtime_error(fmt::format(
          "frame log '{}' is damaged at byte {}: a record claims more bytes than the {} left "
          "after it",
          path_, at, left));
    }
    offset_ = data_.size();
    unreadBytes_ = left;
    unreadOffset_ = at;
    return std::nullopt;
  } catch (const msgpack::size_overflow& e) {
    offset_ = data_.size();
    throw std::runtime_error(fmt::format(
        "frame log '{}' is damaged at byte {}: a declared length beyond its limit ({}; frames "
        "are at most {} bytes)",
        path_, at, e.what(), kMaxFrameBytes));
  } catch (const std::exception& e) {
    offset_ = data_.size();
    throw std::runtime_error(
        fmt::format("frame log '{}' is damaged at byte {}: {}", path_, at, e.what()));
  }
}

std::vector<LogRecord> readFrameLog(const std::string& path) {
  FrameLogReader reader(path);
  std::vector<LogRecord> records;
  while (auto r = reader.next()) records.push_back(std::move(*r));
  return records;
}

}  // namespace naokick::lola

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

void FrameLogWriter::push(Direction direction, std::span<const char> bytes) {
  if (bytes.size() > kMaxFrameBytes) {
    dropped_.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  Slot& slot = *staging_;  // one producer: a member staging slot, copied into the ring
  slot.timeNs = static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                               std::chrono::steady_clock::now() - start_)
                                               .count());
  slot.direction = direction;
  slot.size = static_cast<std::uint16_t>(bytes.size());
  std::copy(bytes.begin(), bytes.end(), slot.bytes.begin());
  if (!ring_->push(slot)) dropped_.fetch_add(1, std::memory_order_relaxed);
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
      p.pack_array(3);
      p.pack_uint64(slot.timeNs);
      p.pack_uint8(static_cast<std::uint8_t>(slot.direction));
      p.pack_bin(slot.size);
      p.pack_bin_body(slot.bytes.data(), slot.size);
      written_.fetch_add(1, std::memory_order_relaxed);
    }
    if (any) std::fflush(file_);
    if (stopping) return;  // everything pushed before stop has been written
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

FrameLogReader::FrameLogReader(const std::string& path) : path_(path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("cannot read frame log '{}'", path));
  data_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  msgpack::object_handle h;
  try {
    h = msgpack::unpack(data_.data(), data_.size(), offset_);
    const auto header = h.get().as<std::tuple<std::string, std::uint32_t, std::uint64_t>>();
    if (std::get<0>(header) != kFrameLogMagic) throw std::runtime_error("bad magic");
    if (std::get<1>(header) != kFrameLogVersion) {
      throw std::runtime_error(
          fmt::format("version {} (this build reads {})", std::get<1>(header), kFrameLogVersion));
    }
    startUnixNs_ = std::get<2>(header);
  } catch (const std::exception& e) {
    throw std::runtime_error(fmt::format("'{}' is not a naokick frame log: {}", path, e.what()));
  }
}

std::optional<LogRecord> FrameLogReader::next() {
  if (offset_ >= data_.size()) return std::nullopt;
  const std::size_t at = offset_;
  try {
    msgpack::object_handle h = msgpack::unpack(data_.data(), data_.size(), offset_);
    const msgpack::object& o = h.get();
    if (o.type != msgpack::type::ARRAY || o.via.array.size != 3 ||
        o.via.array.ptr[2].type != msgpack::type::BIN) {
      throw std::runtime_error("record is not [time, direction, bin]");
    }
    LogRecord r;
    r.timeNs = o.via.array.ptr[0].as<std::uint64_t>();
    const auto dir = o.via.array.ptr[1].as<std::uint32_t>();
    if (dir > 1) throw std::runtime_error(fmt::format("direction {}", dir));
    r.direction = static_cast<Direction>(dir);
    const auto& bin = o.via.array.ptr[2].via.bin;
    r.bytes.assign(bin.ptr, bin.ptr + bin.size);
    return r;
  } catch (const msgpack::insufficient_bytes&) {
    // A log cut short (the recorder was killed mid-write): the complete records stand.
    offset_ = data_.size();
    return std::nullopt;
  } catch (const std::exception& e) {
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

#include "naokick/fakelola/replay_source.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace naokick::fakelola {
namespace {

std::vector<lola::LogRecord> readSensorRecords(const std::string& path) {
  auto records = lola::readFrameLog(path);  // throws naming the file
  std::erase_if(records,
                [](const lola::LogRecord& r) { return r.direction != lola::Direction::Sensor; });
  if (records.empty())
    throw std::runtime_error(fmt::format("frame log '{}' holds no sensor frames", path));
  return records;
}

}  // namespace

ReplaySource::ReplaySource(const std::string& logPath, bool loop)
    : ReplaySource(readSensorRecords(logPath), loop) {}

ReplaySource::ReplaySource(const std::vector<lola::LogRecord>& records, bool loop) : loop_(loop) {
  for (const auto& r : records) {
    if (r.direction == lola::Direction::Sensor) frames_.push_back(r.bytes);
  }
}

std::span<const char> ReplaySource::nextFrame(std::uint64_t) {
  if (next_ == frames_.size()) {
    if (!loop_ || frames_.empty()) return {};
    next_ = 0;
  }
  const std::vector<char>& bytes = frames_[next_++];
  // Only for the report's final position; a frame that does not decode leaves the last one.
  if (decoder_.decodeSensor(bytes, scratch_).ok()) lastPosition_ = scratch_.position;
  return bytes;
}

}  // namespace naokick::fakelola

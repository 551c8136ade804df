#pragma once
// Sensor frames from a frame log (--replay): the Direction::Sensor records, raw bytes as
// recorded, one per cycle; at the end either again from the start (--loop) or nothing more.

#include <string>
#include <vector>

#include "naokick/fakelola/sensor_source.hpp"
#include "naokick/lola/decode.hpp"
#include "naokick/lola/frame_log.hpp"

namespace naokick::fakelola {

class ReplaySource final : public SensorSource {
 public:
  /// Throws std::runtime_error naming the file if it cannot be read or holds no sensor frame.
  ReplaySource(const std::string& logPath, bool loop);
  /// For tests: the records of a log already read.
  ReplaySource(const std::vector<lola::LogRecord>& records, bool loop);

  std::span<const char> nextFrame(std::uint64_t frame) override;
  void command(const lola::ActuatorFrame&, std::uint16_t) override {}
  lola::JointArray<float> measuredPosition() const override { return lastPosition_; }

  std::size_t frameCount() const { return frames_.size(); }

 private:
  std::vector<std::vector<char>> frames_;
  std::size_t next_ = 0;
  bool loop_ = false;
  lola::FrameDecoder decoder_;
  lola::SensorFrame scratch_;
  lola::JointArray<float> lastPosition_;
};

}  // namespace naokick::fakelola

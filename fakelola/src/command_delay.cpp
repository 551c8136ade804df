#include "naokick/fakelola/command_delay.hpp"

#include <stdexcept>
#include <string>

namespace naokick::fakelola {

CommandDelay::CommandDelay(std::size_t frames, const JointCommand& initial)
    : frames_(frames), latest_(initial) {
  if (frames > kMaxCommandDelayFrames) {
    throw std::invalid_argument("command delay of " + std::to_string(frames) +
                                " frames is more than the " +
                                std::to_string(kMaxCommandDelayFrames) + " the line holds");
  }
  line_.fill(initial);
}

const JointCommand& CommandDelay::step() {
  if (frames_ == 0) return latest_;
  // The newest command goes in where the oldest was; the oldest left was written frames_ − 1
  // steps ago, i.e. it followed the reply to the frame `frames_` frames before this one.
  line_[oldest_] = latest_;
  oldest_ = (oldest_ + 1) % frames_;
  return line_[oldest_];
}

}  // namespace naokick::fakelola

#pragma once
// Recorded or rendered frames from disk as a camera: a folder of images (png, jpg, jpeg, ppm,
// bmp; sorted by file name) or one image, each 640×480, converted BGR → YUYV with bgrToYuyv and
// paced at a frame rate on an injectable clock, so the vision pipeline and the dataset tools run
// off the robot and the tests run without sleeping.

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "naokick/vision/frame_source.hpp"

namespace naokick::vision {

struct ImageFileSettings {
  std::filesystem::path path;  // a folder of images, or one image file
  double fps = 30.0;           // images per second; 0: no pacing, every grab gives the next image
  bool loop = true;            // after the last image start again; else NoFrameYet from then on
  /// Gaussian noise on every byte (bgrToYuyv's), a new seed per frame. A real sensor is never
  /// noise-free; with noise a single still image does not look frozen to FrameHealth.
  double noiseSigma = 0.0;
};

/// Whether the extension (any case) is one the source reads: .png .jpg .jpeg .ppm .bmp.
bool isImageFile(const std::filesystem::path& path);

class ImageFileSource final : public FrameSource {
 public:
  using Clock = std::chrono::steady_clock;
  using Now = std::function<Clock::time_point()>;

  explicit ImageFileSource(ImageFileSettings settings, Now now = &Clock::now);

  /// Lists the images and starts at the first. Errors: "no such directory: …", "no such image
  /// file: …", "no images (…) in directory: …", "… is not an image file (…)".
  OpenResult open() override;
  void close() override;
  bool isOpen() const override { return open_; }
  /// The next image when it is due: the first at once, then one every 1/fps on the clock. A
  /// consumer more than a period late gets the next image at once and the schedule restarts
  /// from then (no burst). Errors name the file ("unreadable image: … (why)", "… is 800×600, not
  /// 640×480"); the bad image is skipped, the next grab gives the one after it.
  GrabResult grab(cv::Mat& yuyv) override;

  const std::string& name() const override { return name_; }
  std::string describe() const override;

  const std::vector<std::filesystem::path>& files() const { return files_; }
  /// The index in files() of the image the next grab gives.
  std::size_t nextIndex() const { return next_; }
  /// loop is off and every image has been given.
  bool finished() const { return open_ && !settings_.loop && next_ >= files_.size(); }

 private:
  ImageFileSettings settings_;
  Now now_;
  std::string name_;
  std::vector<std::filesystem::path> files_;
  std::size_t next_ = 0;
  bool open_ = false;
  bool started_ = false;      // the first image since open has been given
  std::uint64_t frames_ = 0;  // since construction: the noise seed
  Clock::time_point due_{};
  Clock::duration period_{};
};

}  // namespace naokick::vision

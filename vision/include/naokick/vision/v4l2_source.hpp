#pragma once
// A NAO camera (or any V4L2 camera) through the kernel's V4L2 interface (<linux/videodev2.h>:
// ioctls and memory-mapped streaming, no OpenCV videoio and none of its FFmpeg and GStreamer),
// asked for YUYV 640×480 at the configured rate with a one-buffer queue, so a frame is at most
// one frame period old. The path is checked first, and the format the device gave is read back
// after, so the errors say what is wrong.
//
// grab() waits for the driver's next frame (≤ 1/fps) and at most readTimeoutS when the camera
// stalls: then it fails with an Error; it never returns NoFrameYet.

#include <filesystem>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "naokick/vision/capture_settings.hpp"
#include "naokick/vision/frame_source.hpp"

namespace naokick::vision {

/// The character-device major number of V4L2 devices (/dev/video*, Linux's devices.txt).
inline constexpr unsigned kV4l2Major = 81;

/// nullopt if `path` (symlinks followed) is a V4L2 character device this process may read and
/// write; else the error: "no such device: …", "… is not a video device (…)", "no permission …".
std::optional<std::string> checkVideoDevice(const std::filesystem::path& path);

/// A captured frame into a YUYV frame: CV_8UC2 480×640 as is (the driver's buffer, rows of its
/// own stride); a CV_8UC1 buffer of 640·480·2 bytes (1×N or 480×1280) reshaped; CV_8UC3 BGR back
/// through bgrToYuyv, which loses the original chroma rounding. Anything else is an Error naming
/// `device` and the layout.
GrabResult captureToYuyv(const cv::Mat& raw, cv::Mat& yuyv, const std::string& device);

class V4l2Source final : public FrameSource {
 public:
  explicit V4l2Source(CaptureSettings settings);
  ~V4l2Source() override;
  V4l2Source(const V4l2Source&) = delete;  // owns a file descriptor and mapped buffers
  V4l2Source& operator=(const V4l2Source&) = delete;

  /// Checks the path, opens it, sets format, rate and the configured controls, reads the format
  /// back (a device that gives other than YUYV 640×480 is an error), maps one buffer and starts
  /// streaming. The controls it refuses, a different rate or more buffers are remarks.
  OpenResult open() override;
  void close() override;
  bool isOpen() const override { return fd_ >= 0; }
  GrabResult grab(cv::Mat& yuyv) override;

  const std::string& name() const override { return name_; }
  std::string describe() const override;

 private:
  // The steps of open(); each error is the message to fail with.
  std::optional<std::string> openCaptureDevice();
  std::optional<std::string> setFormat(std::string& fourcc);
  double setFrameRate(std::vector<std::string>& remarks);  // the rate in effect, 0: unknown
  void setControls(std::vector<std::string>& remarks);
  std::optional<std::string> startStreaming(std::vector<std::string>& remarks);
  /// The message for a failed call: busy, or what failed and errno's text.
  std::string failedCall(const char* what) const;

  CaptureSettings settings_;
  std::string name_;
  std::string given_;     // what the device gave, for describe(); empty until open
  int readTimeoutS_ = 0;  // the wait for a frame in effect since open
  struct Buffer {
    void* start = nullptr;
    std::size_t length = 0;
  };
  int fd_ = -1;
  std::vector<Buffer> buffers_;  // the driver's, memory-mapped
  int bytesPerLine_ = 0;
};

}  // namespace naokick::vision

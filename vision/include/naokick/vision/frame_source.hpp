#pragma once
// Where camera frames come from: a V4L2 device or a folder of images, behind one interface so the
// vision thread, the dataset tools and the tests run the same code. Every source delivers the
// NAO camera's format, YUYV 4:2:2 at 640×480 (CV_8UC2, Y0 U Y1 V), and reports trouble as a
// result naming the device or file: open() and grab() never throw.

#include <opencv2/core.hpp>
#include <string>
#include <utility>

namespace naokick::vision {

inline constexpr int kFrameWidth = 640;
inline constexpr int kFrameHeight = 480;

/// A CV_8UC2 kFrameHeight × kFrameWidth matrix: the one frame layout sources deliver.
inline bool isYuyvFrame(const cv::Mat& m) {
  return m.type() == CV_8UC2 && m.rows == kFrameHeight && m.cols == kFrameWidth;
}

enum class GrabStatus {
  Frame,       // a new frame is in the caller's matrix
  NoFrameYet,  // nothing new (not due yet, or the end of a non-looping folder): try again
  Error,       // the source failed; `message` names the device or file and what is wrong
};

struct GrabResult {
  GrabStatus status = GrabStatus::Error;
  std::string message;  // empty unless status is Error

  static GrabResult frame() { return {GrabStatus::Frame, {}}; }
  static GrabResult noFrameYet() { return {GrabStatus::NoFrameYet, {}}; }
  static GrabResult error(std::string message) { return {GrabStatus::Error, std::move(message)}; }
  bool isFrame() const { return status == GrabStatus::Frame; }
};

/// What open() did. A source may open with remarks (a control the device refused): ok is true
/// and `message` says what was not applied.
struct OpenResult {
  bool ok = false;
  std::string message;

  static OpenResult success(std::string remarks = {}) { return {true, std::move(remarks)}; }
  static OpenResult failure(std::string message) { return {false, std::move(message)}; }
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;

  /// Opens (or reopens) the source. Calling it on an open source closes it first.
  virtual OpenResult open() = 0;
  virtual void close() = 0;
  virtual bool isOpen() const = 0;
  /// One frame into `yuyv`, which is (re)allocated to kFrameHeight × kFrameWidth CV_8UC2 only if
  /// it does not have that shape already, so a caller that keeps its matrix gets no allocation
  /// for the frame itself. On NoFrameYet and Error `yuyv` is left as it was.
  virtual GrabResult grab(cv::Mat& yuyv) = 0;

  /// Short, for log lines: the device path or the image path.
  virtual const std::string& name() const = 0;
  /// Long: what was asked for and, once open, what the source gives.
  virtual std::string describe() const = 0;
};

}  // namespace naokick::vision

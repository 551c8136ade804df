#include "naokick/vision/v4l2_source.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <system_error>
#include <utility>
#include <vector>

#include "naokick/vision/yuyv.hpp"

namespace naokick::vision {

namespace {

const char* fileKind(mode_t mode) {
  if (S_ISREG(mode)) return "a regular file";
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a character device";
}

std::string fourccToString(int fourcc) {
  std::string s(4, '?');
  for (int i = 0; i < 4; ++i) {
    const char c = static_cast<char>((fourcc >> (8 * i)) & 0xff);
    if (c >= 32 && c < 127) s[i] = c;
  }
  return s;
}

/// OpenCV 4.6's V4L2 backend waits for a frame in select() for OPENCV_VIDEOIO_V4L_SELECT_TIMEOUT
/// seconds (default 10), read once per process on the first wait. CAP_PROP_READ_TIMEOUT_MSEC is
/// in 4.6's header but FFmpeg-only: given to a V4L2 open it makes the open fail. So the variable
/// is set here, before the first V4L2 open, unless the environment already sets it. Returns the
/// timeout in effect, s.
int limitV4l2SelectTimeout(int seconds) {
  static std::once_flag once;
  static int effective = 10;
  std::call_once(once, [seconds] {
    ::setenv("OPENCV_VIDEOIO_V4L_SELECT_TIMEOUT", std::to_string(seconds).c_str(), 0);
    effective = std::atoi(std::getenv("OPENCV_VIDEOIO_V4L_SELECT_TIMEOUT"));
  });
  return effective;
}

}  // namespace

std::optional<std::string> checkVideoDevice(const std::filesystem::path& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    const int err = errno;
    if (err == ENOENT || err == ENOTDIR) {
      std::error_code ec;
      if (std::filesystem::is_symlink(path, ec)) {
        return fmt::format("no such device: {} (a symlink to {}, which does not exist)",
                           path.string(), std::filesystem::read_symlink(path, ec).string());
      }
      return fmt::format("no such device: {}", path.string());
    }
    return fmt::format("cannot check {}: {}", path.string(), std::strerror(err));
  }
  if (!S_ISCHR(st.st_mode)) {
    return fmt::format("{} is not a video device ({})", path.string(), fileKind(st.st_mode));
  }
  if (major(st.st_rdev) != kV4l2Major) {
    return fmt::format("{} is not a video device (character device {}:{}; V4L2 devices have {})",
                       path.string(), major(st.st_rdev), minor(st.st_rdev), kV4l2Major);
  }
  if (::access(path.c_str(), R_OK | W_OK) != 0) {
    return fmt::format("no permission to open {} for reading and writing (is the user in 'video'?)",
                       path.string());
  }
  return std::nullopt;
}

GrabResult captureToYuyv(const cv::Mat& raw, cv::Mat& yuyv, const std::string& device) {
  constexpr std::size_t kBytes = std::size_t{kFrameWidth} * kFrameHeight * 2;
  if (raw.empty())
    return GrabResult::error(fmt::format("{}: the backend gave an empty frame", device));
  if (isYuyvFrame(raw)) {
    raw.copyTo(yuyv);
    return GrabResult::frame();
  }
  if (raw.type() == CV_8UC1 && raw.isContinuous() && raw.total() == kBytes) {
    raw.reshape(2, kFrameHeight).copyTo(yuyv);
    return GrabResult::frame();
  }
  if (raw.type() == CV_8UC3 && raw.rows == kFrameHeight && raw.cols == kFrameWidth) {
    bgrToYuyv(raw).copyTo(yuyv);
    return GrabResult::frame();
  }
  return GrabResult::error(
      fmt::format("{}: the backend gave a {}×{} {} frame ({} bytes), not YUYV {}×{}", device,
                  raw.cols, raw.rows, cv::typeToString(raw.type()), raw.total() * raw.elemSize(),
                  kFrameWidth, kFrameHeight));
}

V4l2Source::V4l2Source(CaptureSettings settings)
    : settings_(std::move(settings)), name_(settings_.device.string()) {}

V4l2Source::~V4l2Source() { close(); }

void V4l2Source::close() {
  if (capture_.isOpened()) capture_.release();
}

OpenResult V4l2Source::open() {
  close();
  given_.clear();
  if (auto error = checkVideoDevice(settings_.device)) return OpenResult::failure(*error);
  readTimeoutS_ = limitV4l2SelectTimeout(settings_.readTimeoutS);
  try {
    if (!capture_.open(name_, cv::CAP_V4L2)) {
      return OpenResult::failure(fmt::format(
          "V4L2 could not open {} (busy in another process, or not a capture device)", name_));
    }
    std::vector<std::string> remarks;
    auto set = [&](int property, double value, const char* what) {
      if (!capture_.set(property, value)) remarks.push_back(fmt::format("{} refused", what));
    };
    // The format first: the backend restarts the stream and reallocates buffers for each of these,
    // and the read-back below decides whether they took.
    capture_.set(cv::CAP_PROP_FOURCC, cv::VideoWriter::fourcc('Y', 'U', 'Y', 'V'));
    capture_.set(cv::CAP_PROP_FRAME_WIDTH, settings_.width);
    capture_.set(cv::CAP_PROP_FRAME_HEIGHT, settings_.height);
    set(cv::CAP_PROP_FPS, settings_.fps, "fps");
    // One buffer: read() gives the frame being captured now, not one queued frames ago.
    set(cv::CAP_PROP_BUFFERSIZE, 1, "buffer size 1");
    const bool rawYuyv = capture_.set(cv::CAP_PROP_CONVERT_RGB, 0);

    // Auto modes before the values they would override.
    const CameraControls& c = settings_.controls;
    if (c.autoFocus) set(cv::CAP_PROP_AUTOFOCUS, *c.autoFocus ? 1 : 0, "auto_focus");
    if (c.focus) set(cv::CAP_PROP_FOCUS, *c.focus, "focus");
    if (c.autoExposure) set(cv::CAP_PROP_AUTO_EXPOSURE, *c.autoExposure, "auto_exposure");
    if (c.exposure) set(cv::CAP_PROP_EXPOSURE, *c.exposure, "exposure");
    if (c.gain) set(cv::CAP_PROP_GAIN, *c.gain, "gain");
    if (c.autoWhiteBalance) {
      set(cv::CAP_PROP_AUTO_WB, *c.autoWhiteBalance ? 1 : 0, "auto_white_balance");
    }
    if (c.whiteBalanceTemperature) {
      set(cv::CAP_PROP_WB_TEMPERATURE, *c.whiteBalanceTemperature, "white_balance_temperature");
    }
    if (c.brightness) set(cv::CAP_PROP_BRIGHTNESS, *c.brightness, "brightness");
    if (c.contrast) set(cv::CAP_PROP_CONTRAST, *c.contrast, "contrast");
    if (c.saturation) set(cv::CAP_PROP_SATURATION, *c.saturation, "saturation");
    if (c.hue) set(cv::CAP_PROP_HUE, *c.hue, "hue");
    if (c.sharpness) set(cv::CAP_PROP_SHARPNESS, *c.sharpness, "sharpness");

    const int width = static_cast<int>(capture_.get(cv::CAP_PROP_FRAME_WIDTH));
    const int height = static_cast<int>(capture_.get(cv::CAP_PROP_FRAME_HEIGHT));
    const std::string fourcc = fourccToString(static_cast<int>(capture_.get(cv::CAP_PROP_FOURCC)));
    if (width != settings_.width || height != settings_.height || fourcc != "YUYV") {
      close();
      return OpenResult::failure(fmt::format("{} gave {} {}×{}, not the YUYV {}×{} asked for",
                                             name_, fourcc, width, height, settings_.width,
                                             settings_.height));
    }
    const double fps = capture_.get(cv::CAP_PROP_FPS);
    if (std::abs(fps - settings_.fps) > 0.5) {
      remarks.push_back(fmt::format("runs at {:.1f} fps, not {:.1f}", fps, settings_.fps));
    }
    if (!rawYuyv) {
      remarks.push_back("the backend converts to BGR: frames are converted back to YUYV (lossy)");
    }
    given_ = fmt::format("{} {}×{} at {:.1f} fps, {} buffer(s){}", fourcc, width, height, fps,
                         capture_.get(cv::CAP_PROP_BUFFERSIZE), rawYuyv ? "" : ", via BGR");
    return OpenResult::success(fmt::format("{}", fmt::join(remarks, "; ")));
  } catch (const cv::Exception& e) {
    close();
    return OpenResult::failure(fmt::format("V4L2 {}: OpenCV failed: {}", name_, e.what()));
  }
}

GrabResult V4l2Source::grab(cv::Mat& yuyv) {
  if (!capture_.isOpened()) return GrabResult::error(fmt::format("{} is not open", name_));
  try {
    if (!capture_.read(raw_)) {
      return GrabResult::error(fmt::format(
          "{}: no frame (the driver failed, or none came within {} s)", name_, readTimeoutS_));
    }
  } catch (const cv::Exception& e) {
    return GrabResult::error(fmt::format("{}: OpenCV failed to read: {}", name_, e.what()));
  }
  return captureToYuyv(raw_, yuyv, name_);
}

std::string V4l2Source::describe() const {
  std::string text = fmt::format("V4L2 {}: asks YUYV {}×{} at {:.1f} fps", name_, settings_.width,
                                 settings_.height, settings_.fps);
  if (!given_.empty()) text += fmt::format("; gives {}", given_);
  return text;
}

}  // namespace naokick::vision

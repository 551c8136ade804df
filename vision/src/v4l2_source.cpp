#include "naokick/vision/v4l2_source.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <linux/videodev2.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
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

std::string fourccToString(std::uint32_t fourcc) {
  std::string s(4, '?');
  for (int i = 0; i < 4; ++i) {
    const char c = static_cast<char>((fourcc >> (8 * i)) & 0xff);
    if (c >= 32 && c < 127) s[i] = c;
  }
  return s;
}

/// ioctl, again while a signal interrupts it.
int xioctl(int fd, unsigned long request, void* arg) {
  int r = 0;
  do {
    r = ::ioctl(fd, request, arg);
  } while (r < 0 && errno == EINTR);
  return r;
}

struct Control {
  std::uint32_t id;
  const char* what;
};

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
  if (fd_ < 0) return;
  v4l2_buf_type type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  xioctl(fd_, VIDIOC_STREAMOFF, &type);
  for (const Buffer& b : buffers_) ::munmap(b.start, b.length);
  buffers_.clear();
  ::close(fd_);
  fd_ = -1;
}

std::string V4l2Source::failedCall(const char* what) const {
  const int err = errno;
  return err == EBUSY ? fmt::format("V4L2 could not open {} (busy in another process)", name_)
                      : fmt::format("V4L2 {}: {} failed: {}", name_, what, std::strerror(err));
}

std::optional<std::string> V4l2Source::openCaptureDevice() {
  fd_ = ::open(name_.c_str(), O_RDWR | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) {
    const int err = errno;
    return err == EBUSY ? fmt::format("V4L2 could not open {} (busy in another process)", name_)
                        : fmt::format("V4L2 could not open {}: {}", name_, std::strerror(err));
  }
  v4l2_capability cap{};
  const bool queried = xioctl(fd_, VIDIOC_QUERYCAP, &cap) == 0;
  const std::uint32_t caps =
      (cap.capabilities & V4L2_CAP_DEVICE_CAPS) != 0 ? cap.device_caps : cap.capabilities;
  if (!queried || (caps & V4L2_CAP_VIDEO_CAPTURE) == 0 || (caps & V4L2_CAP_STREAMING) == 0) {
    return fmt::format("V4L2 could not open {} (not a capture device with streaming I/O)", name_);
  }
  return std::nullopt;
}

std::optional<std::string> V4l2Source::setFormat(std::string& fourcc) {
  // The format first: the driver adjusts what it cannot give, and the read-back below decides.
  v4l2_format format{};
  format.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  format.fmt.pix.width = static_cast<std::uint32_t>(settings_.width);
  format.fmt.pix.height = static_cast<std::uint32_t>(settings_.height);
  format.fmt.pix.pixelformat = V4L2_PIX_FMT_YUYV;
  format.fmt.pix.field = V4L2_FIELD_NONE;
  if (xioctl(fd_, VIDIOC_S_FMT, &format) != 0 && errno == EBUSY) return failedCall("VIDIOC_S_FMT");
  format = {};
  format.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  if (xioctl(fd_, VIDIOC_G_FMT, &format) != 0) return failedCall("VIDIOC_G_FMT");
  const int width = static_cast<int>(format.fmt.pix.width);
  const int height = static_cast<int>(format.fmt.pix.height);
  fourcc = fourccToString(format.fmt.pix.pixelformat);
  if (width != settings_.width || height != settings_.height || fourcc != "YUYV") {
    return fmt::format("{} gave {} {}×{}, not the YUYV {}×{} asked for", name_, fourcc, width,
                       height, settings_.width, settings_.height);
  }
  bytesPerLine_ = std::max(static_cast<int>(format.fmt.pix.bytesperline), width * 2);
  return std::nullopt;
}

double V4l2Source::setFrameRate(std::vector<std::string>& remarks) {
  v4l2_streamparm parm{};
  parm.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  parm.parm.capture.timeperframe = {1000,
                                    static_cast<std::uint32_t>(std::lround(settings_.fps * 1000))};
  if (xioctl(fd_, VIDIOC_S_PARM, &parm) != 0 ||
      (parm.parm.capture.capability & V4L2_CAP_TIMEPERFRAME) == 0) {
    remarks.push_back("fps refused");
  }
  parm = {};
  parm.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  double fps = 0.0;  // 0: the driver does not say
  if (xioctl(fd_, VIDIOC_G_PARM, &parm) == 0 && parm.parm.capture.timeperframe.numerator > 0) {
    fps = static_cast<double>(parm.parm.capture.timeperframe.denominator) /
          parm.parm.capture.timeperframe.numerator;
  }
  if (fps > 0.0 && std::abs(fps - settings_.fps) > 0.5) {
    remarks.push_back(fmt::format("runs at {:.1f} fps, not {:.1f}", fps, settings_.fps));
  }
  return fps;
}

void V4l2Source::setControls(std::vector<std::string>& remarks) {
  // Auto modes before the values they would override.
  const CameraControls& c = settings_.controls;
  auto set = [&](Control control, double value) {
    v4l2_control v{control.id, static_cast<std::int32_t>(std::lround(value))};
    if (xioctl(fd_, VIDIOC_S_CTRL, &v) != 0)
      remarks.push_back(fmt::format("{} refused", control.what));
  };
  if (c.autoFocus) set({V4L2_CID_FOCUS_AUTO, "auto_focus"}, *c.autoFocus ? 1 : 0);
  if (c.focus) set({V4L2_CID_FOCUS_ABSOLUTE, "focus"}, *c.focus);
  if (c.autoExposure) set({V4L2_CID_EXPOSURE_AUTO, "auto_exposure"}, *c.autoExposure);
  if (c.exposure) set({V4L2_CID_EXPOSURE_ABSOLUTE, "exposure"}, *c.exposure);
  if (c.gain) set({V4L2_CID_GAIN, "gain"}, *c.gain);
  if (c.autoWhiteBalance) {
    set({V4L2_CID_AUTO_WHITE_BALANCE, "auto_white_balance"}, *c.autoWhiteBalance ? 1 : 0);
  }
  if (c.whiteBalanceTemperature) {
    set({V4L2_CID_WHITE_BALANCE_TEMPERATURE, "white_balance_temperature"},
        *c.whiteBalanceTemperature);
  }
  if (c.brightness) set({V4L2_CID_BRIGHTNESS, "brightness"}, *c.brightness);
  if (c.contrast) set({V4L2_CID_CONTRAST, "contrast"}, *c.contrast);
  if (c.saturation) set({V4L2_CID_SATURATION, "saturation"}, *c.saturation);
  if (c.hue) set({V4L2_CID_HUE, "hue"}, *c.hue);
  if (c.sharpness) set({V4L2_CID_SHARPNESS, "sharpness"}, *c.sharpness);
}

std::optional<std::string> V4l2Source::startStreaming(std::vector<std::string>& remarks) {
  // One buffer: the frame grab() gives is the one captured since the last grab, not one queued
  // frames ago. A driver may insist on more.
  v4l2_requestbuffers request{};
  request.count = 1;
  request.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  request.memory = V4L2_MEMORY_MMAP;
  if (xioctl(fd_, VIDIOC_REQBUFS, &request) != 0) {
    return failedCall("VIDIOC_REQBUFS (mmap streaming)");
  }
  if (request.count == 0) return fmt::format("V4L2 {}: the driver gave no buffers", name_);
  if (request.count != 1) {
    remarks.push_back(fmt::format("buffer size 1 refused ({} buffers)", request.count));
  }
  for (std::uint32_t i = 0; i < request.count; ++i) {
    v4l2_buffer buffer{};
    buffer.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    buffer.memory = V4L2_MEMORY_MMAP;
    buffer.index = i;
    if (xioctl(fd_, VIDIOC_QUERYBUF, &buffer) != 0) return failedCall("VIDIOC_QUERYBUF");
    void* start =
        ::mmap(nullptr, buffer.length, PROT_READ | PROT_WRITE, MAP_SHARED, fd_, buffer.m.offset);
    if (start == MAP_FAILED) return failedCall("mmap");
    buffers_.push_back({start, buffer.length});
    if (xioctl(fd_, VIDIOC_QBUF, &buffer) != 0) return failedCall("VIDIOC_QBUF");
  }
  v4l2_buf_type type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  if (xioctl(fd_, VIDIOC_STREAMON, &type) != 0) return failedCall("VIDIOC_STREAMON");
  return std::nullopt;
}

OpenResult V4l2Source::open() {
  close();
  given_.clear();
  if (auto error = checkVideoDevice(settings_.device)) return OpenResult::failure(*error);
  readTimeoutS_ = settings_.readTimeoutS;
  const auto fail = [this](std::string message) {
    close();
    return OpenResult::failure(std::move(message));
  };
  if (auto error = openCaptureDevice()) return fail(*error);
  std::string fourcc;
  if (auto error = setFormat(fourcc)) return fail(*error);
  std::vector<std::string> remarks;
  const double fps = setFrameRate(remarks);
  setControls(remarks);
  if (auto error = startStreaming(remarks)) return fail(*error);
  given_ =
      fmt::format("{} {}×{} at {}, {} buffer(s)", fourcc, settings_.width, settings_.height,
                  fps > 0.0 ? fmt::format("{:.1f} fps", fps) : "an unknown rate", buffers_.size());
  return OpenResult::success(fmt::format("{}", fmt::join(remarks, "; ")));
}

GrabResult V4l2Source::grab(cv::Mat& yuyv) {
  if (fd_ < 0) return GrabResult::error(fmt::format("{} is not open", name_));
  auto noFrame = [this] {
    return GrabResult::error(fmt::format(
        "{}: no frame (the driver failed, or none came within {} s)", name_, readTimeoutS_));
  };
  pollfd p{fd_, POLLIN, 0};
  int ready = 0;
  do {
    ready = ::poll(&p, 1, readTimeoutS_ * 1000);
  } while (ready < 0 && errno == EINTR);
  if (ready <= 0 || (p.revents & POLLIN) == 0) return noFrame();

  v4l2_buffer buffer{};
  buffer.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  buffer.memory = V4L2_MEMORY_MMAP;
  if (xioctl(fd_, VIDIOC_DQBUF, &buffer) != 0 || buffer.index >= buffers_.size()) {
    return noFrame();
  }
  GrabResult result = GrabResult::frame();
  const std::size_t needed =
      std::size_t(bytesPerLine_) * (kFrameHeight - 1) + std::size_t{kFrameWidth} * 2;
  if ((buffer.flags & V4L2_BUF_FLAG_ERROR) != 0) {
    result = GrabResult::error(fmt::format("{}: the driver marked the frame as corrupt", name_));
  } else if (buffer.bytesused < needed || buffers_[buffer.index].length < needed) {
    result =
        GrabResult::error(fmt::format("{}: the driver gave {} bytes, not the {} of YUYV {}×{}",
                                      name_, buffer.bytesused, needed, kFrameWidth, kFrameHeight));
  } else {
    const cv::Mat raw(kFrameHeight, kFrameWidth, CV_8UC2, buffers_[buffer.index].start,
                      static_cast<std::size_t>(bytesPerLine_));
    result = captureToYuyv(raw, yuyv, name_);
  }
  if (xioctl(fd_, VIDIOC_QBUF, &buffer) != 0) {
    return GrabResult::error(
        fmt::format("{}: VIDIOC_QBUF failed: {}", name_, std::strerror(errno)));
  }
  return result;
}

std::string V4l2Source::describe() const {
  std::string text = fmt::format("V4L2 {}: asks YUYV {}×{} at {:.1f} fps", name_, settings_.width,
                                 settings_.height, settings_.fps);
  if (!given_.empty()) text += fmt::format("; gives {}", given_);
  return text;
}

}  // namespace naokick::vision

#pragma once
// The `capture:` section of config/camera.yaml: which V4L2 device, the format asked of it, the
// camera controls to set, and when the supervisor calls the camera stalled or frozen.

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>

#include "naokick/config/yaml_reader.hpp"

namespace naokick::vision {

/// Controls set through OpenCV's V4L2 properties after the format, each only if present. Values
/// are the driver's own (OpenCV's range normalisation is off by default since 4.x); a control
/// the device refuses is reported when it opens, not an error.
struct CameraControls {
  std::optional<bool> autoFocus;         // CAP_PROP_AUTOFOCUS → V4L2_CID_FOCUS_AUTO
  std::optional<double> focus;           // CAP_PROP_FOCUS → V4L2_CID_FOCUS_ABSOLUTE
  std::optional<int> autoExposure;       // CAP_PROP_AUTO_EXPOSURE → V4L2_CID_EXPOSURE_AUTO (menu)
  std::optional<double> exposure;        // CAP_PROP_EXPOSURE → V4L2_CID_EXPOSURE_ABSOLUTE
  std::optional<double> gain;            // CAP_PROP_GAIN
  std::optional<bool> autoWhiteBalance;  // CAP_PROP_AUTO_WB → V4L2_CID_AUTO_WHITE_BALANCE
  std::optional<double> whiteBalanceTemperature;  // CAP_PROP_WB_TEMPERATURE, K
  std::optional<double> brightness;
  std::optional<double> contrast;
  std::optional<double> saturation;
  std::optional<double> hue;
  std::optional<double> sharpness;
};

struct CaptureSettings {
  std::filesystem::path device = "/dev/video-bottom";
  int width = 640;  // only 640 × 480 is accepted: the vision pipeline's frame
  int height = 480;
  double fps = 30.0;
  /// How long OpenCV's V4L2 backend waits in select() for a frame before read() fails. Whole
  /// seconds: OpenCV 4.6 reads it once per process from OPENCV_VIDEOIO_V4L_SELECT_TIMEOUT.
  int readTimeoutS = 1;
  std::chrono::steady_clock::duration stallTimeout = std::chrono::seconds(1);
  int frozenFrames = 30;
  std::chrono::steady_clock::duration reopenBackoffInitial = std::chrono::milliseconds(100);
  std::chrono::steady_clock::duration reopenBackoffMax = std::chrono::seconds(2);
  CameraControls controls;
};

/// Loads the `capture:` section of camera.yaml. Throws config::ConfigError naming the file and
/// the key at fault (missing, out of range, not a boolean, an unknown key).
CaptureSettings loadCaptureSettings(const std::filesystem::path& cameraYaml);
/// The same from camera.yaml already read (and layered: config::ConfigDir::load).
CaptureSettings readCaptureSettings(const config::YamlNode& root);

}  // namespace naokick::vision

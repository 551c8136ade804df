#pragma once
// The `capture:` section of config/camera.yaml: which V4L2 device, the format asked of it, the
// camera controls to set, and when the supervisor calls the camera stalled or frozen.

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>

#include "naokick/config/yaml_reader.hpp"

namespace naokick::vision {

/// Controls set with VIDIOC_S_CTRL after the format, each only if present. Values are the
/// driver's own units; a control the device refuses is reported when it opens, not an error.
struct CameraControls {
  std::optional<bool> autoFocus;                  // V4L2_CID_FOCUS_AUTO
  std::optional<double> focus;                    // V4L2_CID_FOCUS_ABSOLUTE
  std::optional<int> autoExposure;                // V4L2_CID_EXPOSURE_AUTO (menu)
  std::optional<double> exposure;                 // V4L2_CID_EXPOSURE_ABSOLUTE
  std::optional<double> gain;                     // V4L2_CID_GAIN
  std::optional<bool> autoWhiteBalance;           // V4L2_CID_AUTO_WHITE_BALANCE
  std::optional<double> whiteBalanceTemperature;  // V4L2_CID_WHITE_BALANCE_TEMPERATURE, K
  std::optional<double> brightness;               // V4L2_CID_BRIGHTNESS
  std::optional<double> contrast;                 // V4L2_CID_CONTRAST
  std::optional<double> saturation;               // V4L2_CID_SATURATION
  std::optional<double> hue;                      // V4L2_CID_HUE
  std::optional<double> sharpness;                // V4L2_CID_SHARPNESS
};

struct CaptureSettings {
  std::filesystem::path device = "/dev/video-bottom";
  int width = 640;  // only 640 × 480 is accepted: the vision pipeline's frame
  int height = 480;
  double fps = 30.0;
  /// How long grab() waits for the driver's next frame before it fails, whole seconds.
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

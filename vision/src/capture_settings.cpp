#include "naokick/vision/capture_settings.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string_view>

#include "naokick/config/yaml_reader.hpp"
#include "naokick/vision/frame_source.hpp"

namespace naokick::vision {

namespace {

using Duration = std::chrono::steady_clock::duration;

constexpr std::array<std::string_view, 10> kCaptureKeys = {"device",
                                                           "width",
                                                           "height",
                                                           "fps",
                                                           "read_timeout_s",
                                                           "stall_timeout_s",
                                                           "frozen_frames",
                                                           "reopen_backoff_initial_s",
                                                           "reopen_backoff_max_s",
                                                           "controls"};

constexpr std::array<std::string_view, 12> kControlKeys = {"auto_focus",
                                                           "focus",
                                                           "auto_exposure",
                                                           "exposure",
                                                           "gain",
                                                           "auto_white_balance",
                                                           "white_balance_temperature",
                                                           "brightness",
                                                           "contrast",
                                                           "saturation",
                                                           "hue",
                                                           "sharpness"};

/// A typo in an optional key would silently do nothing: every key must be a known one.
template <std::size_t N>
void rejectUnknownKeys(const config::YamlNode& map, const std::array<std::string_view, N>& known) {
  if (!map.node().IsMap()) map.fail("is not a map");
  for (const auto& kv : map.node()) {
    const auto key = kv.first.as<std::string>();
    if (std::find(known.begin(), known.end(), key) == known.end()) {
      map.fail(fmt::format("unknown key '{}' (known: {})", key, fmt::join(known, ", ")));
    }
  }
}

int wholeNumber(const config::YamlNode& map, const std::string& key, int lo, int hi) {
  const double v = map.number(key, lo, hi);
  if (v != std::floor(v)) map.child(key).fail(fmt::format("{} is not a whole number", v));
  return static_cast<int>(v);
}

bool boolean(const config::YamlNode& map, const std::string& key) {
  const config::YamlNode c = map.child(key);
  bool v = false;
  if (!c.node().IsScalar() || !YAML::convert<bool>::decode(c.node(), v)) {
    c.fail(fmt::format("'{}' is not true or false", c.node().as<std::string>("?")));
  }
  return v;
}

Duration seconds(double s) {
  return std::chrono::duration_cast<Duration>(std::chrono::duration<double>(s));
}

CameraControls loadControls(const config::YamlNode& c) {
  rejectUnknownKeys(c, kControlKeys);
  CameraControls k;
  auto number = [&c](const char* key, std::optional<double>& out) {
    if (c.has(key)) out = c.number(key);
  };
  auto flag = [&c](const char* key, std::optional<bool>& out) {
    if (c.has(key)) out = boolean(c, key);
  };
  flag("auto_focus", k.autoFocus);
  number("focus", k.focus);
  // V4L2_CID_EXPOSURE_AUTO is a menu: 0 auto, 1 manual, 2 shutter priority, 3 aperture priority.
  if (c.has("auto_exposure")) k.autoExposure = wholeNumber(c, "auto_exposure", 0, 3);
  number("exposure", k.exposure);
  number("gain", k.gain);
  flag("auto_white_balance", k.autoWhiteBalance);
  number("white_balance_temperature", k.whiteBalanceTemperature);
  number("brightness", k.brightness);
  number("contrast", k.contrast);
  number("saturation", k.saturation);
  number("hue", k.hue);
  number("sharpness", k.sharpness);
  return k;
}

}  // namespace

CaptureSettings loadCaptureSettings(const std::filesystem::path& cameraYaml) {
  return readCaptureSettings(config::YamlNode::load(cameraYaml));
}

CaptureSettings readCaptureSettings(const config::YamlNode& root) {
  const config::YamlNode c = root.child("capture");
  rejectUnknownKeys(c, kCaptureKeys);
  CaptureSettings s;

  const config::YamlNode device = c.child("device");
  if (!device.node().IsScalar() || device.node().as<std::string>().empty()) {
    device.fail("is not a device path");
  }
  s.device = device.node().as<std::string>();

  s.width = wholeNumber(c, "width", 1, 4096);
  if (s.width != kFrameWidth) {
    c.child("width").fail(fmt::format("{} is not {}: the vision pipeline takes 640×480 frames",
                                      s.width, kFrameWidth));
  }
  s.height = wholeNumber(c, "height", 1, 4096);
  if (s.height != kFrameHeight) {
    c.child("height").fail(fmt::format("{} is not {}: the vision pipeline takes 640×480 frames",
                                       s.height, kFrameHeight));
  }
  s.fps = c.number("fps", 1.0, 120.0);
  if (c.has("read_timeout_s")) s.readTimeoutS = wholeNumber(c, "read_timeout_s", 1, 60);
  s.stallTimeout = seconds(c.number("stall_timeout_s", 0.01, 60.0));
  s.frozenFrames = wholeNumber(c, "frozen_frames", 2, 100000);

  const double initial =
      c.has("reopen_backoff_initial_s") ? c.number("reopen_backoff_initial_s", 0.001, 60.0) : 0.1;
  const double max =
      c.has("reopen_backoff_max_s") ? c.number("reopen_backoff_max_s", 0.001, 600.0) : 2.0;
  if (max < initial) {
    c.child(c.has("reopen_backoff_max_s") ? "reopen_backoff_max_s" : "reopen_backoff_initial_s")
        .fail(fmt::format("back-off max {} s is below its initial {} s", max, initial));
  }
  s.reopenBackoffInitial = seconds(initial);
  s.reopenBackoffMax = seconds(max);

  if (c.has("controls")) s.controls = loadControls(c.child("controls"));
  return s;
}

}  // namespace naokick::vision

#include "naokick/vision/dms_config.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "naokick/config/yaml_reader.hpp"

namespace naokick::vision {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kRadToDeg = 180.0 / std::numbers::pi;

std::string text(const config::YamlNode& node, const std::string& key) {
  const config::YamlNode c = node.child(key);
  if (!c.node().IsScalar()) c.fail("is not a name");
  return c.node().as<std::string>();
}

std::vector<std::string> names(const config::YamlNode& node, const std::string& key) {
  const config::YamlNode c = node.child(key);
  if (!c.node().IsSequence() || c.node().size() == 0) c.fail("is not a list of network names");
  std::vector<std::string> out;
  for (const auto& n : c.node()) {
    if (!n.IsScalar()) c.fail("is not a list of network names");
    out.push_back(n.as<std::string>());
  }
  return out;
}

/// [lo, hi] in degrees → radians, lo ≤ hi.
void range(const config::YamlNode& node, const std::string& key, double& lo, double& hi) {
  const config::YamlNode c = node.child(key);
  if (!c.node().IsSequence() || c.node().size() != 2) c.fail("is not [min_deg, max_deg]");
  try {
    lo = c.node()[0].as<double>() * kDeg;
    hi = c.node()[1].as<double>() * kDeg;
  } catch (const YAML::Exception&) {
    c.fail("is not [min_deg, max_deg]");
  }
  if (!(lo <= hi) || !std::isfinite(lo) || !std::isfinite(hi)) c.fail("min is above max");
}

DmsNetworkConfig loadNetwork(const config::YamlNode& n, const std::string& name,
                             const config::ConfigDir& dir) {
  DmsNetworkConfig c;
  c.name = name;
  const std::string camera = text(n, "camera");
  if (camera == "top") {
    c.task.camera = Camera::Top;
  } else if (camera == "bottom") {
    c.task.camera = Camera::Bottom;
  } else {
    n.child("camera").fail(fmt::format("unknown camera '{}' (top or bottom)", camera));
  }
  c.task.pointHeightM = n.number("point_height_m", 0.0, 0.3);
  c.task.headPoseInput = n.has("head_yaw_range_deg");
  if (c.task.headPoseInput) {
    range(n, "head_yaw_range_deg", c.task.headYawMinRad, c.task.headYawMaxRad);
    range(n, "head_pitch_range_deg", c.task.headPitchMinRad, c.task.headPitchMaxRad);
  } else {
    c.task.headYawRad = n.number("head_yaw_deg", -120.0, 120.0) * kDeg;
    c.task.headPitchRad = n.number("head_pitch_deg", -40.0, 30.0) * kDeg;
  }
  c.task.maxDistanceM = n.number("max_distance_m", 0.05, 20.0);
  c.task.marginPx = n.number("margin_px", 0.0, 100.0);
  c.task.pixelNoisePx = n.number("pixel_noise_px", 0.0, 10.0);

  const config::YamlNode layers = n.child("layers");
  if (!layers.node().IsSequence()) layers.fail("is not a list of layer sizes");
  try {
    for (const auto& l : layers.node()) c.layers.push_back(l.as<int>());
  } catch (const YAML::Exception&) {
    layers.fail("is not a list of integer layer sizes");
  }
  const int inputs = c.task.headPoseInput ? 4 : 2;
  if (c.layers.size() < 2 || c.layers.front() != inputs || c.layers.back() != 2) {
    layers.fail(fmt::format("must start with {} inputs ({}) and end with 2 outputs", inputs,
                            c.task.headPoseInput ? "x_I, y_I, head yaw, head pitch" : "x_I, y_I"));
  }
  for (int w : c.layers) {
    if (w < 1 || w > dms::kMaxWidth) {
      layers.fail(fmt::format("a layer of {} is outside 1..{}", w, dms::kMaxWidth));
    }
  }

  const std::filesystem::path weights = text(n, "weights");
  c.weights = weights.is_absolute() ? weights : dir.resolve(weights);
  if (n.has("dataset")) {
    const config::YamlNode d = n.child("dataset");
    if (d.has("train")) c.dataset.train = d.integer("train", 1, 1000000);
    if (d.has("test")) c.dataset.test = d.integer("test", 0, 1000000);
    if (d.has("eval")) c.dataset.eval = d.integer("eval", 0, 10000000);
    if (d.has("seed"))
      c.dataset.seed = static_cast<std::uint64_t>(d.integer("seed", 0, 2000000000));
  }
  if (n.has("training")) c.training = dms::readTrainOptions(n.child("training"));
  return c;
}

}  // namespace

std::string DmsTask::describe() const {
  const char* cam = camera == Camera::Top ? "top" : "bottom";
  if (!headPoseInput) {
    return fmt::format("{} camera, point height {:.4f} m, head yaw {:.1f}° pitch {:.1f}°", cam,
                       pointHeightM, headYawRad * kRadToDeg, headPitchRad * kRadToDeg);
  }
  return fmt::format(
      "{} camera, point height {:.4f} m, head yaw {:.1f}..{:.1f}° pitch {:.1f}..{:.1f}°", cam,
      pointHeightM, headYawMinRad * kRadToDeg, headYawMaxRad * kRadToDeg,
      headPitchMinRad * kRadToDeg, headPitchMaxRad * kRadToDeg);
}

const DmsNetworkConfig& DmsConfig::network(const std::string& name) const {
  for (const auto& n : networks) {
    if (n.name == name) return n;
  }
  std::string known;
  for (const auto& n : networks) known += (known.empty() ? "" : ", ") + n.name;
  throw config::ConfigError(fmt::format("dms.yaml: no network '{}' (known: {})", name, known));
}

std::optional<HeadAngles> DmsConfig::ballLookHeadPose() const {
  if (ballNetworks.empty()) throw config::ConfigError("dms.yaml: use: no ball network");
  const DmsTask& task = network(ballNetworks.front()).task;
  if (task.headPoseInput) return std::nullopt;
  return HeadAngles{task.headYawRad, task.headPitchRad};
}

DmsConfig loadDmsConfig(const std::filesystem::path& file) {
  return readDmsConfig(config::YamlNode::load(file), config::ConfigDir(file.parent_path()));
}

DmsConfig readDmsConfig(const config::YamlNode& root, const config::ConfigDir& dir) {
  const config::YamlNode nets = root.child("networks");
  const std::vector<std::string> networkNames = nets.keys();
  if (networkNames.empty()) nets.fail("is not a map of networks");
  DmsConfig cfg;
  for (const auto& name : networkNames) {
    cfg.networks.push_back(loadNetwork(nets.child(name), name, dir));
  }
  const config::YamlNode use = root.child("use");
  cfg.ballNetworks = names(use, "ball");
  cfg.targetNetworks = names(use, "target");
  cfg.fixedPoseToleranceRad = use.number("fixed_pose_tolerance_deg", 0.0, 10.0) * kDeg;
  for (const auto* list : {&cfg.ballNetworks, &cfg.targetNetworks}) {
    for (const auto& name : *list) {
      bool known = false;
      for (const auto& n : cfg.networks) known = known || n.name == name;
      if (!known) {
        use.fail(fmt::format("names network '{}', which is not under networks", name));
      }
    }
  }
  root.refuseUnread();
  return cfg;
}

}  // namespace naokick::vision

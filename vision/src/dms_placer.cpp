#include "naokick/vision/dms_placer.hpp"

#include <fmt/format.h>

#include <cmath>

#include "naokick/config/config_error.hpp"
#include "naokick/dms/mlp_io.hpp"

namespace naokick::vision {

DmsPlacer::DmsPlacer(const DmsConfig& config) : tolerance_(config.fixedPoseToleranceRad) {
  auto load = [&](const std::vector<std::string>& names, std::vector<Loaded>& into) {
    for (const std::string& name : names) {
      const DmsNetworkConfig& c = config.network(name);
      dms::Mlp net = dms::loadMlp(c.weights);
      if (net.sizes() != c.layers) {
        throw config::ConfigError(fmt::format(
            "{}: the layers of network '{}' ({} of them) do not match dms.yaml's layers",
            c.weights.string(), name, net.sizes().size()));
      }
      into.push_back({c, std::move(net)});
    }
  };
  load(config.ballNetworks, ball_);
  load(config.targetNetworks, target_);
}

const DmsPlacer::Loaded* DmsPlacer::find(DmsObject object, Camera camera, double yaw,
                                         double pitch) const noexcept {
  for (const Loaded& l : object == DmsObject::Ball ? ball_ : target_) {
    const DmsTask& t = l.config.task;
    if (t.camera != camera) continue;
    const bool fits = t.headPoseInput ? yaw >= t.headYawMinRad && yaw <= t.headYawMaxRad &&
                                            pitch >= t.headPitchMinRad && pitch <= t.headPitchMaxRad
                                      : std::abs(yaw - t.headYawRad) <= tolerance_ &&
                                            std::abs(pitch - t.headPitchRad) <= tolerance_;
    if (fits) return &l;
  }
  return nullptr;
}

const DmsNetworkConfig* DmsPlacer::select(DmsObject object, Camera camera, double yaw,
                                          double pitch) const noexcept {
  const Loaded* l = find(object, camera, yaw, pitch);
  return l != nullptr ? &l->config : nullptr;
}

DmsPlacement DmsPlacer::place(DmsObject object, Camera camera, const Pixel& pixel,
                              double headYawRad, double headPitchRad) const noexcept {
  const Loaded* l = find(object, camera, headYawRad, headPitchRad);
  if (l == nullptr) return {};
  const ImagePoint p = pixelToImageFrame(pixel);
  Eigen::Vector4d in(p.x, p.y, headYawRad, headPitchRad);
  const Eigen::Vector2d g =
      l->config.task.headPoseInput ? l->net.infer(in) : l->net.infer(in.head<2>());
  if (!g.allFinite()) return {};
  return {true, g, l->config.name.c_str()};
}

}  // namespace naokick::vision

#pragma once
// The DMS on the robot: a detected object's pixel and the head pose → its ground point in {R},
// through the trained network that fits the camera and the head pose (config/dms.yaml `use:`).
// Loading allocates; place() does not (fixed-size inputs, Mlp::infer).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "naokick/dms/mlp.hpp"
#include "naokick/vision/dms_config.hpp"

namespace naokick::vision {

enum class DmsObject { Ball, Target };

struct DmsPlacement {
  bool placed = false;  // false: no network fits this camera and head pose
  Eigen::Vector2d groundR = Eigen::Vector2d::Zero();
  const char* network = "";  // the network's name (owned by the placer)
};

class DmsPlacer {
 public:
  /// Loads the weights of every network named under `use:`. Throws config::ConfigError naming
  /// the weight file at fault, or the network whose weights do not match its layers.
  explicit DmsPlacer(const DmsConfig& config);

  /// Real-time safe: no allocation, no exceptions.
  DmsPlacement place(DmsObject object, Camera camera, const Pixel& pixel, double headYawRad,
                     double headPitchRad) const noexcept;

  /// The first network that serves (object, camera, head pose), or nullptr.
  const DmsNetworkConfig* select(DmsObject object, Camera camera, double headYawRad,
                                 double headPitchRad) const noexcept;

 private:
  struct Loaded {
    DmsNetworkConfig config;
    dms::Mlp net;
  };
  std::vector<Loaded> ball_;
  std::vector<Loaded> target_;
  double tolerance_ = 0.0;
  const Loaded* find(DmsObject object, Camera camera, double yaw, double pitch) const noexcept;
};

}  // namespace naokick::vision

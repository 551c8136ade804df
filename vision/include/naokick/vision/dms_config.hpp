#pragma once
// config/dms.yaml: the DMS networks — what each places (camera, point height, head pose or head
// range), how its data are made (counts, seeds, modelled detector noise), its layer sizes, how it
// is trained, and where its weights live — and which networks the robot uses for the ball and
// the target. See docs/dms.md.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "naokick/config/config_dir.hpp"
#include "naokick/dms/training.hpp"
#include "naokick/vision/camera_model.hpp"
#include "naokick/vision/projection.hpp"

namespace naokick::vision {

/// What one DMS network places: an object of one height seen by one camera, at one head pose
/// (the paper's α = 0°, β = 25°) or — for the head-pose network — anywhere in a head range.
struct DmsTask {
  Camera camera = Camera::Bottom;
  double pointHeightM = 0.0325;              // the ball centre's height; 0 for a goal-post base
  double headYawRad = 0.0;                   // the fixed pose (α)
  double headPitchRad = 0.4363323129985824;  // β = 25°
  bool headPoseInput = false;                // the network also takes head yaw and pitch
  double headYawMinRad = 0.0;                // the head range sampled when headPoseInput
  double headYawMaxRad = 0.0;
  double headPitchMinRad = 0.0;
  double headPitchMaxRad = 0.0;
  double maxDistanceM = 5.0;  // ground points farther than this from {R}'s origin are not sampled
  double marginPx = 0.0;      // the pixel stays this far inside the image (a whole ball is seen)
  double pixelNoisePx = 0.1;  // σ of the modelled detector error per pixel axis
  std::string describe() const;
};

struct DmsDatasetSizes {
  int train = 425;         // the paper's 425 training pairs
  int test = 20;           // and 20 test pairs
  int eval = 2000;         // the evaluation beyond the paper
  std::uint64_t seed = 1;  // train, test and eval use seed, seed + 1, seed + 2
};

struct DmsNetworkConfig {
  std::string name;
  DmsTask task;
  std::vector<int> layers;        // {inputs, hidden..., 2}
  std::filesystem::path weights;  // absolute (relative paths in the file are to its folder)
  DmsDatasetSizes dataset;
  dms::TrainOptions training;
};

struct HeadAngles {
  double yawRad = 0.0;
  double pitchRad = 0.0;
};

struct DmsConfig {
  std::vector<DmsNetworkConfig> networks;
  /// The networks the robot places the ball / the target with: the first whose head pose
  /// matches (fixed-pose networks: within fixedPoseToleranceRad; head-pose networks: inside
  /// their range) is used.
  std::vector<std::string> ballNetworks;
  std::vector<std::string> targetNetworks;
  double fixedPoseToleranceRad = 0.0087;  // 0.5°
  /// Throws config::ConfigError naming the network if unknown.
  const DmsNetworkConfig& network(const std::string& name) const;
  /// The head pose naokick --auto looks at the ball with: the fixed pose the first of
  /// ballNetworks was trained at, or nullopt when that network takes the head pose as an input
  /// (the stand's head then). Throws config::ConfigError if there is no ball network.
  std::optional<HeadAngles> ballLookHeadPose() const;
};

/// Loads dms.yaml; every error is a config::ConfigError naming the file and the key.
DmsConfig loadDmsConfig(const std::filesystem::path& file);
/// The same from dms.yaml already read (and layered); a relative weights path is resolved in
/// `dir`, so a robot's override folder may hold its own weights (dms/<network>.yaml).
DmsConfig readDmsConfig(const config::YamlNode& root, const config::ConfigDir& dir);

}  // namespace naokick::vision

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

#include "naokick/dms/training.hpp"
#include "naokick/vision/dms_dataset.hpp"

namespace naokick::vision {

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

}  // namespace naokick::vision

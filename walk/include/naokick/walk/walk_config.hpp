#pragma once
// config/walk.yaml: the gait's timing and sizes, the ZMP preview's weights, and the speeds and
// accelerations a walk may be asked for. Read once, before anything moves.

#include <filesystem>

#include "naokick/config/yaml_reader.hpp"

namespace naokick::walk {

struct WalkConfig {
  // gait
  double stepS = 0.0;           // one step: both feet down for doubleSupportS, then one foot
  double doubleSupportS = 0.0;  // the ZMP moves to the new support foot meanwhile
  double stepHeightM = 0.0;     // the swing sole's lift at mid-step
  double startS = 0.0;          // before the first step: the CoM onto the first support foot
  double endS = 0.0;            // after the last step: the ZMP back between the feet
  double settleS = 0.0;         // then held while the CoM comes to rest over it
  bool stanceBalance = false;   // the tick's stance balance (motion.yaml balance) while walking
  // zmp_preview
  double previewHorizonS = 0.0;
  double trackingWeight = 0.0;  // on the ZMP's error (per m²)
  double jerkWeight = 0.0;      // on the CoM's jerk (per (m/s³)²)
  // limits
  double forwardMps = 0.0;
  double backwardMps = 0.0;
  double sidewaysMps = 0.0;
  double turnRadPerS = 0.0;
  double accelerationMps2 = 0.0;
  double turnAccelerationRadPerS2 = 0.0;
  double longestWalkS = 0.0;  // the time at speed a request may ask for
};

/// Reads walk.yaml's root; throws config::ConfigError naming the key at fault. Not real-time safe.
WalkConfig readWalkConfig(const config::YamlNode& root);
WalkConfig loadWalkConfig(const std::filesystem::path& file);

}  // namespace naokick::walk

#pragma once
// Joint limits and speeds from config/joints.yaml, and the step a joint may take in one LoLA
// cycle. Loaded once, before any stiffness is set.

#include <filesystem>

#include "naokick/config/config_error.hpp"
#include "naokick/config/yaml_reader.hpp"
#include "naokick/lola/cycle.hpp"
#include "naokick/lola/joints.hpp"

namespace naokick::model {

struct JointLimit {
  double minRad = 0.0;
  double maxRad = 0.0;
  double speedRadPerS = 0.0;  // the motor's no-load speed
  bool contains(double q) const { return q >= minRad && q <= maxRad; }
  /// The fastest a command may move at `speedFraction` of the no-load speed, and the largest
  /// change of it in `cycles` LoLA cycles: the one rule the safety filter, joint paths and the
  /// kick planner share.
  double maxSpeedRadPerS(double speedFraction) const { return speedFraction * speedRadPerS; }
  double maxStepRad(double speedFraction, double cycles = 1.0) const {
    return maxSpeedRadPerS(speedFraction) * lola::kCycleS * cycles;
  }
};

using JointLimits = lola::JointArray<JointLimit>;

/// Throws config::ConfigError naming the file and the key at fault (missing joint, min ≥ max, …).
/// Not real-time safe.
JointLimits loadJointLimits(const std::filesystem::path& file);
/// The same from joints.yaml already read (and layered: config::ConfigDir::load).
JointLimits readJointLimits(const config::YamlNode& root);

}  // namespace naokick::model

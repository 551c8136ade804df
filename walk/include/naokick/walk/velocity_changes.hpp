#pragma once
// A walk whose velocity is changed while it goes: the changes asked for, each from a time after
// the walk began. The seeded random ones are the soak's (docs/walk.md): a new velocity every
// 2–5 s, anywhere inside a share of walk.yaml's limits' ellipse, backward and turning included.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "naokick/walk/walk_config.hpp"

namespace naokick::walk {

struct VelocityChange {
  double atS = 0.0;  // after the walk began
  double vxMps = 0.0;
  double vyMps = 0.0;
  double omegaRadPerS = 0.0;
};

/// Changes written out: "T:vx,vy,ω" items (s, m/s, m/s, rad/s) separated by ';', their times
/// rising from 0. Throws std::invalid_argument naming `option` and the item at fault. Not
/// real-time safe.
[[nodiscard]] std::vector<VelocityChange> parseVelocityChanges(const std::string& text,
                                                               std::string_view option);

/// A new velocity every `minGapS`–`maxGapS` (uniform) from t = 0 until `forS`, each uniform in
/// the ball of radius `share` of the limits' ellipse. The same seed gives the same changes (on
/// the same standard library). Not real-time safe.
[[nodiscard]] std::vector<VelocityChange> randomVelocityChanges(std::uint64_t seed, double forS,
                                                                const WalkConfig& config,
                                                                double share = 0.8,
                                                                double minGapS = 2.0,
                                                                double maxGapS = 5.0);

}  // namespace naokick::walk

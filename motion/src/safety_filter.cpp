#include "naokick/motion/safety_filter.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

namespace naokick::motion {
namespace {

/// The float range inside [lo, hi]: float(0.5149) is above 0.5149, so round inwards.
std::pair<float, float> floatRangeInside(double lo, double hi) {
  auto flo = static_cast<float>(lo);
  auto fhi = static_cast<float>(hi);
  if (static_cast<double>(flo) < lo) flo = std::nextafter(flo, fhi);
  if (static_cast<double>(fhi) > hi) fhi = std::nextafter(fhi, flo);
  return {flo, fhi};
}

}  // namespace

SafetyFilter::SafetyFilter(const model::JointLimits& limits, const SafetyConfig& safety)
    : maxStiffnessStep_(static_cast<float>(safety.stiffnessRatePerS * kCycleS)) {
  for (std::size_t i = 0; i < lola::kJointCount; ++i) {
    maxStep_[i] = static_cast<float>(limits[i].maxStepRad(safety.speedFraction));
    std::tie(minF_[i], maxF_[i]) = floatRangeInside(limits[i].minRad, limits[i].maxRad);
    lastPosition_[i] = std::clamp(0.0F, minF_[i], maxF_[i]);
  }
}

void SafetyFilter::reset(const lola::JointArray<float>& positionRad,
                         const lola::JointArray<float>& stiffness) {
  for (std::size_t i = 0; i < lola::kJointCount; ++i) {
    const float lo = minF_[i];
    const float hi = maxF_[i];
    lastPosition_[i] =
        std::isfinite(positionRad[i]) ? std::clamp(positionRad[i], lo, hi) : lastPosition_[i];
    lastStiffness_[i] = std::isfinite(stiffness[i]) ? std::clamp(stiffness[i], 0.0F, 1.0F) : 0.0F;
  }
}

void SafetyFilter::apply(lola::ActuatorFrame& cmd) {
  for (std::size_t i = 0; i < lola::kJointCount; ++i) {
    float q = cmd.position[i];
    if (!std::isfinite(q)) {
      ++counters_.nonFinite;
      q = lastPosition_[i];
    }
    const float lo = minF_[i];
    const float hi = maxF_[i];
    if (q < lo || q > hi) {
      // A float limit one rounding step outside is not worth counting: a config value right
      // on its limit (LElbowRoll −0.0349) lands there; anything more is a motion's mistake.
      if (q < lo - 1e-6F || q > hi + 1e-6F) ++counters_.clamped;
      q = std::clamp(q, lo, hi);
    }
    const float step = q - lastPosition_[i];
    if (std::abs(step) > maxStep_[i]) {
      ++counters_.rateLimited;
      // The last position is inside the limits and so is q: the cut step stays inside too.
      q = lastPosition_[i] + std::copysign(maxStep_[i], step);
    }
    cmd.position[i] = q;
    lastPosition_[i] = q;

    float s = cmd.stiffness[i];
    if (!std::isfinite(s)) {
      ++counters_.nonFinite;
      s = lastStiffness_[i];
    }
    s = std::clamp(s, 0.0F, 1.0F);
    const float ds = s - lastStiffness_[i];
    if (std::abs(ds) > maxStiffnessStep_) {
      ++counters_.stiffnessLimited;
      s = lastStiffness_[i] + std::copysign(maxStiffnessStep_, ds);
    }
    cmd.stiffness[i] = s;
    lastStiffness_[i] = s;
  }
}

}  // namespace naokick::motion

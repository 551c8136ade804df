#include "naokick/walk/footsteps.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace naokick::walk {
namespace {

using model::Side;

constexpr std::size_t index(Side s) { return s == Side::Left ? 0 : 1; }

/// The speed's share of its limit; infinite where the limit is 0 and the speed is not.
double share(double v, double limit) {
  if (v == 0.0) return 0.0;
  return limit > 0.0 ? std::abs(v) / limit : INFINITY;
}

/// The foot that starts: the one on the side the walk goes (sideways first, then turning).
Side firstSwing(const WalkRequest& r) {
  if (r.vyMps != 0.0) return r.vyMps > 0.0 ? Side::Left : Side::Right;
  if (r.omegaRadPerS != 0.0) return r.omegaRadPerS > 0.0 ? Side::Left : Side::Right;
  return Side::Left;
}

/// Whether `swing` is the foot on the side a motion of sign `v` goes (it takes the motion).
bool leads(Side swing, double v) { return swing == Side::Left ? v > 0.0 : v < 0.0; }

/// How many steps the ramp up (and down) takes inside the acceleration limits.
int rampSteps(const WalkRequest& r, const WalkConfig& c) {
  const double linearS = std::max(std::abs(r.vxMps), std::abs(r.vyMps)) / c.accelerationMps2;
  const double turnS = std::abs(r.omegaRadPerS) / c.turnAccelerationRadPerS2;
  return static_cast<int>(std::ceil(std::max(linearS, turnS) / c.stepS));
}

/// The walk frame's motion on step k of n at full speed's fraction `s`, taken by `swing`.
GroundPose stepMotion(const WalkRequest& r, const WalkConfig& c, Side swing, double s) {
  const double t = s * c.stepS;
  return {r.vxMps * t, leads(swing, r.vyMps) ? 2.0 * r.vyMps * t : 0.0,
          leads(swing, r.omegaRadPerS) ? 2.0 * r.omegaRadPerS * t : 0.0};
}

bool samePose(const GroundPose& a, const GroundPose& b) {
  return std::abs(a.x - b.x) < 1e-9 && std::abs(a.y - b.y) < 1e-9 && std::abs(a.yaw - b.yaw) < 1e-9;
}

}  // namespace

GroundPose GroundPose::then(const GroundPose& d) const {
  const Eigen::Vector2d p = apply({d.x, d.y});
  return {p.x(), p.y(), yaw + d.yaw};
}

Eigen::Vector2d GroundPose::apply(const Eigen::Vector2d& p) const {
  return Eigen::Vector2d(x, y) + Eigen::Rotation2Dd(yaw) * p;
}

Eigen::Isometry3d GroundPose::isometry() const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  t.translation() = Eigen::Vector3d(x, y, 0.0);
  return t;
}

std::string requestRefusal(const WalkRequest& r, const WalkConfig& c) {
  for (double v : {r.vxMps, r.vyMps, r.omegaRadPerS, r.forS}) {
    if (!std::isfinite(v)) return "walk: a speed or the duration is not a finite number";
  }
  if (r.forS <= 0.0 || r.forS > c.longestWalkS) {
    return fmt::format("walk: {} s is not in (0, {}] s (walk.yaml limits.longest_walk_s)", r.forS,
                       c.longestWalkS);
  }
  const double vx = share(r.vxMps, r.vxMps >= 0.0 ? c.forwardMps : c.backwardMps);
  const double vy = share(r.vyMps, c.sidewaysMps);
  const double w = share(r.omegaRadPerS, c.turnRadPerS);
  const char* vxKey = r.vxMps >= 0.0 ? "forward_mps" : "backward_mps";
  if (vx > 1.0) return fmt::format("walk: vx {} m/s is past walk.yaml limits.{}", r.vxMps, vxKey);
  if (vy > 1.0)
    return fmt::format("walk: vy {} m/s is past walk.yaml limits.sideways_mps", r.vyMps);
  if (w > 1.0) {
    return fmt::format("walk: ω {} rad/s is past walk.yaml limits.turn_rad_per_s", r.omegaRadPerS);
  }
  const double together = vx * vx + vy * vy + w * w;
  if (together > 1.0 + 1e-9) {
    return fmt::format(
        "walk: ({}, {}, {}) asks for {:.0f} % of the limits together (their ellipse, walk.yaml "
        "limits): at most 100 %",
        r.vxMps, r.vyMps, r.omegaRadPerS, 100.0 * std::sqrt(together));
  }
  return "";
}

FootstepPlan planFootsteps(const WalkRequest& r, const WalkConfig& c,
                           const std::array<GroundPose, 2>& standSoles) {
  FootstepPlan plan;
  std::array<GroundPose, 2> feet = standSoles;
  const int n = std::max(1, static_cast<int>(std::lround(r.forS / c.stepS)));
  const double ramp = static_cast<double>(rampSteps(r, c) + 1);
  Side swing = firstSwing(r);
  GroundPose w;
  auto stepTo = [&](Side side, const GroundPose& to) {
    plan.steps.push_back({side, feet[index(side)], to, feet[index(model::otherSide(side))]});
    feet[index(side)] = to;
  };
  for (int k = 0; k < n; ++k) {
    const double s = std::min({1.0, (k + 1) / ramp, (n - k) / ramp});
    w = w.then(stepMotion(r, c, swing, s));
    stepTo(swing, w.then(standSoles[index(swing)]));
    swing = model::otherSide(swing);
  }
  // Close up: each foot not yet at its stand place in the last W steps there, in turn.
  for (int k = 0; k < 2; ++k) {
    const GroundPose home = w.then(standSoles[index(swing)]);
    if (!samePose(feet[index(swing)], home)) stepTo(swing, home);
    swing = model::otherSide(swing);
  }
  plan.end = w;
  return plan;
}

}  // namespace naokick::walk

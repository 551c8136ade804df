#include "naokick/walk/footsteps.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "naokick/config/number_list.hpp"

namespace naokick::walk {
namespace {

using model::Side;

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

Eigen::Vector3d velocityOf(const WalkRequest& r) { return {r.vxMps, r.vyMps, r.omegaRadPerS}; }

/// How many steps a change of velocity by `dv` (vx, vy, ω) takes inside the acceleration limits.
int rampSteps(const Eigen::Vector3d& dv, const WalkConfig& c) {
  const double linearS = std::max(std::abs(dv.x()), std::abs(dv.y())) / c.accelerationMps2;
  const double turnS = std::abs(dv.z()) / c.turnAccelerationRadPerS2;
  return static_cast<int>(std::ceil(std::max(linearS, turnS) / c.stepS));
}

/// The walk frame's motion over one step at velocity `v` (vx, vy, ω), taken by `swing`.
GroundPose stepMotion(const Eigen::Vector3d& v, const WalkConfig& c, Side swing) {
  const double t = c.stepS;
  return {v.x() * t, leads(swing, v.y()) ? 2.0 * v.y() * t : 0.0,
          leads(swing, v.z()) ? 2.0 * v.z() * t : 0.0};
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

/// Why a walk-to cannot be walked; "" when it can.
std::string walkToRefusal(const GroundPose& to) {
  for (double v : {to.x, to.y, to.yaw}) {
    if (!std::isfinite(v)) return "walk-to: x, y or θ is not a finite number";
  }
  if (std::hypot(to.x, to.y) > kLongestWalkToM) {
    return fmt::format("walk-to: ({}, {}) m is farther than {} m", to.x, to.y, kLongestWalkToM);
  }
  if (std::abs(to.yaw) > std::numbers::pi) return "walk-to: θ is not within ±180°";
  return "";
}

/// The scale (≤ 1) that brings a step's motion d inside the limits' ellipse at fraction `s`.
double ellipseScale(const GroundPose& d, const WalkConfig& c, Side swing, double s) {
  const double t = s * c.stepS;
  const double vx = d.x / (t * (d.x >= 0.0 ? c.forwardMps : c.backwardMps));
  const double vy = leads(swing, d.y) ? d.y / (2.0 * t * c.sidewaysMps) : 0.0;
  const double w = leads(swing, d.yaw) ? d.yaw / (2.0 * t * c.turnRadPerS) : 0.0;
  const double n = std::sqrt(vx * vx + vy * vy + w * w);
  return n > 1.0 ? 1.0 / n : 1.0;
}

/// The walk frame's motion toward `rest` (what is left, in W's frame) on a step of `swing` at
/// full speed's fraction `s`: sideways and turning only by the leading foot, all inside the
/// limits' ellipse.
GroundPose stepToward(const GroundPose& rest, const WalkConfig& c, Side swing, double s) {
  GroundPose d{rest.x, leads(swing, rest.y) ? rest.y : 0.0,
               leads(swing, rest.yaw) ? rest.yaw : 0.0};
  const double k = ellipseScale(d, c, swing, s);
  return {k * d.x, k * d.y, k * d.yaw};
}

/// `to` seen from `from`: the motion left.
GroundPose relative(const GroundPose& from, const GroundPose& to) {
  const Eigen::Vector2d p =
      Eigen::Rotation2Dd(-from.yaw) * Eigen::Vector2d(to.x - from.x, to.y - from.y);
  return {p.x(), p.y(), std::remainder(to.yaw - from.yaw, 2.0 * std::numbers::pi)};
}

WalkRequest parseWalkRequest(const std::string& velocity, double forS, const std::string& to,
                             std::string_view velocityOption, std::string_view toOption) {
  if (!to.empty()) {
    const std::vector<double> p = config::parseNumberList(to, 3, toOption);
    return walkToRequest({p[0], p[1], p[2] * std::numbers::pi / 180.0});
  }
  const std::vector<double> v = config::parseNumberList(velocity, 3, velocityOption);
  return velocityRequest(v[0], v[1], v[2], forS);
}

std::string requestRefusal(const WalkRequest& r, const WalkConfig& c) {
  if (r.to) return walkToRefusal(*r.to);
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

namespace {

/// A turning step lands the sole this much farther out per radian it turns: at 0.63 rad (the
/// turning limit's step) 22 mm, which keeps the soles ≥ 10 mm apart (tested).
constexpr double kWiderPerTurnMPerRad = 0.035;

/// The steps for the request (velocity or target) into `plan`; the final W returned.
class StepWriter {
 public:
  StepWriter(FootstepPlan& plan, const std::array<GroundPose, 2>& standSoles)
      : plan_(plan), stand_(standSoles), feet_(standSoles) {}
  StepWriter(FootstepPlan& plan, const std::array<GroundPose, 2>& standSoles, const StepState& from)
      : plan_(plan), stand_(standSoles), feet_(from.feet), w_(from.frame) {}
  /// W moved by `d`, the swing sole to its stand place in the new W; when the step turns, that
  /// much wider (turning W about its origin swings the sole's heel toward the other foot).
  /// `velocity` is noted with the step.
  void step(Side swing, const GroundPose& d, const Eigen::Vector3d& velocity) {
    w_ = w_.then(d);
    const double wider = model::sideSign(swing) * kWiderPerTurnMPerRad * std::abs(d.yaw);
    stepTo(swing, w_.then(stand_[model::sideIndex(swing)]).then({0.0, wider, 0.0}));
    plan_.steps.back().velocity = velocity;
  }
  /// Each foot not yet at its stand place in W steps there, `first` first.
  void closeUp(Side first) {
    Side swing = first;
    for (int k = 0; k < 2; ++k) {
      const GroundPose home = w_.then(stand_[model::sideIndex(swing)]);
      if (!samePose(feet_[model::sideIndex(swing)], home)) stepTo(swing, home);
      swing = model::otherSide(swing);
    }
    plan_.end = w_;
  }
  const GroundPose& w() const { return w_; }

 private:
  void stepTo(Side side, const GroundPose& to) {
    plan_.steps.push_back({side, feet_[model::sideIndex(side)], to,
                           feet_[model::sideIndex(model::otherSide(side))], w_,
                           Eigen::Vector3d::Zero()});
    feet_[model::sideIndex(side)] = to;
  }
  FootstepPlan& plan_;
  std::array<GroundPose, 2> stand_;
  std::array<GroundPose, 2> feet_;
  GroundPose w_;
};

/// A walk-to: steps toward the target, each as large as the limits allow (ramped up from the
/// stand), until W is there; sideways and turning by the leading foot.
void walkTo(const GroundPose& to, double share, const WalkConfig& c, StepWriter& out, Side& swing) {
  const double ramp =
      std::max(c.forwardMps / c.accelerationMps2, c.turnRadPerS / c.turnAccelerationRadPerS2) /
          c.stepS +
      1.0;
  const int most = static_cast<int>(std::ceil(kLongestWalkToM / (c.stepS * 0.02))) + 8;
  for (int k = 0; k < most; ++k) {
    const GroundPose rest = relative(out.w(), to);
    if (std::hypot(rest.x, rest.y) < 1e-4 && std::abs(rest.yaw) < 1e-3) return;
    const double s = share * std::min(1.0, (k + 1) / ramp);
    const GroundPose d = stepToward(rest, c, swing, s);
    // A leading step takes twice the sideways and turning motion (see stepMotion).
    out.step(swing, d, Eigen::Vector3d(d.x, d.y / 2.0, d.yaw / 2.0) / c.stepS);
    swing = model::otherSide(swing);
  }
}

}  // namespace

FootstepPlan planFootsteps(const WalkRequest& r, const WalkConfig& c,
                           const std::array<GroundPose, 2>& standSoles) {
  FootstepPlan plan;
  if (r.to) {
    StepWriter out(plan, standSoles);
    Side swing = r.to->y != 0.0 ? (r.to->y > 0.0 ? Side::Left : Side::Right)
                                : (r.to->yaw > 0.0 ? Side::Left : Side::Right);
    walkTo(*r.to, r.toSpeedShare, c, out, swing);
    out.closeUp(swing);
    return plan;
  }
  StepWriter out(plan, standSoles);
  const int n = std::max(1, static_cast<int>(std::lround(r.forS / c.stepS)));
  const double ramp = static_cast<double>(rampSteps(velocityOf(r), c) + 1);
  Side swing = firstSwing(r);
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d v = velocityOf(r) * std::min({1.0, (k + 1) / ramp, (n - k) / ramp});
    out.step(swing, stepMotion(v, c, swing), v);
    swing = model::otherSide(swing);
  }
  out.closeUp(swing);
  return plan;
}

FootstepPlan continueFootsteps(const WalkRequest& r, const WalkConfig& c,
                               const std::array<GroundPose, 2>& standSoles, const StepState& from) {
  FootstepPlan plan;
  StepWriter out(plan, standSoles, from);
  const Eigen::Vector3d target = velocityOf(r);
  const int n = std::max(1, static_cast<int>(std::lround(r.forS / c.stepS)));
  const double change = static_cast<double>(rampSteps(target - from.velocity, c) + 1);
  const double down =
      static_cast<double>(rampSteps(target.cwiseAbs().cwiseMax(from.velocity.cwiseAbs()), c) + 1);
  Side swing = model::otherSide(from.lastSwing);
  for (int k = 0; k < n; ++k) {
    // Toward the new velocity, then down to a stop at the end: each inside the limits.
    const Eigen::Vector3d toward =
        from.velocity + (target - from.velocity) * std::min(1.0, (k + 1) / change);
    const Eigen::Vector3d v = toward * std::min(1.0, (n - k) / down);
    out.step(swing, stepMotion(v, c, swing), v);
    swing = model::otherSide(swing);
  }
  out.closeUp(swing);
  return plan;
}

}  // namespace naokick::walk

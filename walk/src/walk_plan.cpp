#include "naokick/walk/walk_plan.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "naokick/lola/cycle.hpp"
#include "naokick/model/center_of_mass.hpp"
#include "naokick/model/forward_kinematics.hpp"
#include "naokick/model/leg_ik.hpp"
#include "naokick/model/minimum_jerk.hpp"
#include "naokick/model/rotation.hpp"
#include "naokick/model/support_polygon.hpp"
#include "naokick/walk/zmp_preview.hpp"

namespace naokick::walk {
namespace {

using Eigen::Isometry3d;
using Eigen::Vector2d;
using Eigen::Vector3d;
using model::Side;

constexpr double kDt = lola::kCycleS;
constexpr std::size_t kLeft = 0;
constexpr std::size_t kRight = 1;

Vector2d lerp(const Vector2d& a, const Vector2d& b, double s) { return a + s * (b - a); }

GroundPose groundOf(const Isometry3d& t) {
  return {t.translation().x(), t.translation().y(), std::atan2(t.linear()(1, 0), t.linear()(0, 0))};
}

/// What the walk starts from: the torso and the soles at the stand, its CoM, in {R}.
struct StandFrame {
  Isometry3d torso;
  std::array<GroundPose, 2> soles;
  Vector3d com;
};

StandFrame standFrame(const WalkBody& body) {
  const model::RobotModel& m = body.robot.model;
  const Isometry3d torso = model::robotFrameInTorso(m, body.standRad).inverse(Eigen::Isometry);
  StandFrame s{torso, {}, torso * model::comInTorso(m, body.standRad)};
  for (Side side : {Side::Left, Side::Right}) {
    s.soles[model::sideIndex(side)] =
        groundOf(torso * model::soleInTorso(m, side, model::legAngles(body.standRad, side)));
  }
  return s;
}

/// One tick of the walk: the soles in the start frame, the ZMP's reference, who supports.
struct TickPlan {
  std::array<Isometry3d, 2> soles;
  Vector2d zmpRef;
  model::Support support = model::Support::Both;
  Side ikSupport = Side::Left;  // the leg the IK meets exactly (the shared HipYawPitch)
};

/// Builds the ticks in order: the feet where they are, the ZMP moving between references.
class Schedule {
 public:
  Schedule(const model::RobotModel& m, const std::array<GroundPose, 2>& feet)
      : m_(m), feet_(feet) {}

  /// Both feet down while the ZMP reference goes from `from` to `to` over `ticks`.
  void shiftZmp(const Vector2d& from, const Vector2d& to, std::size_t ticks, Side ikSupport) {
    for (std::size_t i = 1; i <= ticks; ++i) {
      const double s = model::minimumJerk(static_cast<double>(i) / static_cast<double>(ticks));
      ticks_.push_back({{feet_[kLeft].isometry(), feet_[kRight].isometry()},
                        lerp(from, to, s),
                        model::Support::Both,
                        ikSupport});
    }
  }
  /// The swing sole carried from its place to `step.to` over `ticks`, the ZMP on the support.
  void swing(const Footstep& step, std::size_t ticks, double heightM) {
    const std::size_t sw = model::sideIndex(step.swing);
    const Side support = model::otherSide(step.swing);
    for (std::size_t i = 1; i <= ticks; ++i) {
      const double s = static_cast<double>(i) / static_cast<double>(ticks);
      const double e = model::minimumJerk(s);
      const GroundPose g{step.from.x + e * (step.to.x - step.from.x),
                         step.from.y + e * (step.to.y - step.from.y),
                         step.from.yaw + e * (step.to.yaw - step.from.yaw)};
      TickPlan t{{feet_[kLeft].isometry(), feet_[kRight].isometry()},
                 centreOf(support),
                 model::supportOn(support),
                 support};
      t.soles[sw] = g.isometry();
      t.soles[sw].translation().z() = heightM * model::liftBump(s);
      ticks_.push_back(t);
    }
    feet_[sw] = step.to;
  }
  /// One tick with the feet where they are and the ZMP's reference at `zmp`.
  void hold(const Vector2d& zmp, model::Support support, Side ikSupport) {
    ticks_.push_back(
        {{feet_[kLeft].isometry(), feet_[kRight].isometry()}, zmp, support, ikSupport});
  }
  std::size_t size() const { return ticks_.size(); }
  Vector2d centreOf(Side s) const {
    return feet_[model::sideIndex(s)].apply(m_.sole.centreInSoleM(s));
  }
  std::vector<TickPlan> take() { return std::move(ticks_); }

 private:
  const model::RobotModel& m_;
  std::array<GroundPose, 2> feet_;
  std::vector<TickPlan> ticks_;
};

/// Where the schedule starts: the stand, or a boundary of a walk under way.
struct ScheduleStart {
  const StandFrame& stand;
  const WalkBoundary* from = nullptr;
};

/// The ticks of `plan` from `start`; `atStep` gets each step's boundary tick.
std::vector<TickPlan> scheduleOf(const WalkBody& body, const WalkConfig& c,
                                 const ScheduleStart& start, const FootstepPlan& plan,
                                 std::vector<std::size_t>& atStep) {
  const WalkBoundary* from = start.from;
  Schedule s(body.robot.model, from != nullptr ? from->steps.feet : start.stand.soles);
  const Vector2d standCom = start.stand.com.head<2>();
  Side last = model::otherSide(plan.steps.front().swing);
  if (from != nullptr) {
    last = model::otherSide(from->steps.lastSwing);
    s.hold(s.centreOf(last), from->support, last);  // tick 0: the boundary, as it was planned
  } else {
    s.shiftZmp(standCom, s.centreOf(last), lola::cyclesIn(c.startS), last);
  }
  for (const Footstep& step : plan.steps) {
    atStep.push_back(s.size() - 1);
    const Side support = model::otherSide(step.swing);
    s.shiftZmp(s.centreOf(last), s.centreOf(support), lola::cyclesIn(c.doubleSupportS), support);
    s.swing(step, lola::cyclesIn(c.stepS - c.doubleSupportS), c.stepHeightM);
    last = support;
  }
  const Vector2d home = plan.end.apply(standCom);
  s.shiftZmp(s.centreOf(last), home, lola::cyclesIn(c.endS), last);
  s.shiftZmp(home, home, lola::cyclesIn(c.settleS) + 1, last);
  return s.take();
}

/// The CoM the preview plans for the schedule's ZMP reference, both axes.
struct ComPath {
  PreviewGains gains;
  std::vector<Vector3d> x, y;  // position, velocity, acceleration per tick
};

ComPath comPathOf(const WalkConfig& c, const ScheduleStart& start,
                  const std::vector<TickPlan>& ticks) {
  const StandFrame& stand = start.stand;
  ComPath p{previewGains(kDt, stand.com.z(), lola::cyclesIn(c.previewHorizonS),
                         {c.trackingWeight, c.jerkWeight}),
            {},
            {}};
  std::vector<double> rx, ry;
  for (const TickPlan& t : ticks) {
    rx.push_back(t.zmpRef.x());
    ry.push_back(t.zmpRef.y());
  }
  const WalkBoundary* from = start.from;
  p.x = comForZmp(p.gains, rx, from ? from->comX : Vector3d(stand.com.x(), 0.0, 0.0));
  p.y = comForZmp(p.gains, ry, from ? from->comY : Vector3d(stand.com.y(), 0.0, 0.0));
  return p;
}

/// The mean of the feet's yaws (the torso faces between them).
double meanYaw(const TickPlan& t) {
  const Vector2d a = t.soles[kLeft].linear().col(0).head<2>();
  const Vector2d b = t.soles[kRight].linear().col(0).head<2>();
  const Vector2d m = a.normalized() + b.normalized();
  return std::atan2(m.y(), m.x());
}

struct Posed {
  model::JointAngles q;
  model::LegsIkResult legs;
  double comErrorM = 0.0;
};

model::LegsIkResult legsFor(const WalkBody& body, const TickPlan& t, const Isometry3d& torso) {
  const Isometry3d inv = torso.inverse(Eigen::Isometry);
  return model::solveLegsIk(body.robot.model, body.robot.limits, inv * t.soles[kLeft],
                            inv * t.soles[kRight], t.ikSupport);
}

/// The legs for tick `t` with the torso at `yaw`, shifted until the model's CoM is on `comXY`.
Posed poseAtYaw(const WalkBody& body, const StandFrame& stand, const TickPlan& t,
                const Vector2d& comXY, double yaw) {
  const model::RobotModel& m = body.robot.model;
  Isometry3d torso = stand.torso;
  torso.linear() = model::rotZ(yaw) * stand.torso.linear();
  const Vector2d standOffset = stand.torso.translation().head<2>() - stand.com.head<2>();
  torso.translation().head<2>() = comXY + Eigen::Rotation2Dd(yaw) * standOffset;
  Posed p{body.standRad, legsFor(body, t, torso), 0.0};
  for (int it = 0; it < 8; ++it) {
    p.legs.writeTo(p.q);
    const Vector2d err = comXY - (torso * model::comInTorso(m, p.q)).head<2>();
    p.comErrorM = err.norm();
    if (p.comErrorM < 1e-7) break;
    torso.translation().head<2>() += err;
    p.legs = legsFor(body, t, torso);
  }
  p.legs.writeTo(p.q);
  return p;
}

/// The same with the torso's yaw chosen (by the secant method, from between the feet) so that
/// the leg on the shared HipYawPitch meets its sole's yaw as well as the support leg does.
Posed poseFor(const WalkBody& body, const StandFrame& stand, const TickPlan& t,
              const Vector2d& comXY) {
  double y0 = meanYaw(t);
  Posed p0 = poseAtYaw(body, stand, t, comXY, y0);
  double e0 = p0.legs.otherLeg.soleYawErrorRad;
  if (std::abs(e0) < 1e-9) return p0;
  double y1 = y0 + 0.5 * e0;
  for (int it = 0; it < 4; ++it) {
    Posed p1 = poseAtYaw(body, stand, t, comXY, y1);
    const double e1 = p1.legs.otherLeg.soleYawErrorRad;
    if (std::abs(e1) >= std::abs(e0) && it > 0) return p0;
    if (std::abs(e1) < 1e-9 || e1 == e0) return p1;
    const double next = y1 - e1 * (y1 - y0) / (e1 - e0);
    y0 = y1;
    e0 = e1;
    p0 = std::move(p1);
    y1 = next;
  }
  return p0;
}

void refuse(WalkPlan& plan, std::string why) {
  plan.accepted = false;
  plan.message = std::move(why);
  plan.trajectory.reset();
}

std::string unreachable(const model::LegsIkResult& legs, double t) {
  const Side side = legs.supportLeg.reachable() ? model::otherSide(legs.support) : legs.support;
  return fmt::format("walk: at t = {:.3f} s the {} leg cannot reach its sole: {}", t,
                     side == Side::Left ? "left" : "right", model::describe(legs.leg(side), side));
}

/// The joints' step from `last` to `q` against what one tick allows; false past it.
bool judgeSpeed(const WalkBody& body, const model::JointAngles& last, const model::JointAngles& q,
                WalkDiagnostics& d) {
  for (std::size_t i = 0; i < lola::kJointCount; ++i) {
    const double ratio =
        std::abs(q[i] - last[i]) / body.robot.limits[i].maxStepRad(body.speedFraction);
    if (ratio > d.maxSpeedRatio) {
      d.maxSpeedRatio = ratio;
      d.fastestJoint = static_cast<lola::Joint>(i);
    }
  }
  return d.maxSpeedRatio <= 1.0;
}

/// The planned ZMP's margin inside the support sole on one foot (the cart-table's ZMP).
void judgeZmp(const WalkBody& body, const ComPath& com, const TickPlan& t, std::size_t k,
              WalkDiagnostics& d) {
  const Vector2d zmp(zmpOf(com.gains, com.x[k]), zmpOf(com.gains, com.y[k]));
  d.maxZmpErrorM = std::max(d.maxZmpErrorM, (zmp - t.zmpRef).norm());
  if (t.support == model::Support::Both) return;
  const Side side = t.ikSupport;
  const Vector3d inSole =
      t.soles[model::sideIndex(side)].inverse(Eigen::Isometry) * Vector3d(zmp.x(), zmp.y(), 0);
  d.minZmpMarginM = std::min(d.minZmpMarginM,
                             model::soleEdgeMarginM(body.robot.model.sole, side, inSole.head<2>()));
}

/// Every tick's pose into the trajectory, judged; false (and refused) at the first that fails.
bool buildTrajectory(const WalkBody& body, const ScheduleStart& start,
                     const std::vector<TickPlan>& ticks, const ComPath& com, bool stanceBalance,
                     WalkPlan& plan) {
  const StandFrame& stand = start.stand;
  WalkDiagnostics& d = plan.diagnostics;
  plan.trajectory = std::make_unique<model::JointTrajectory>();
  plan.trajectory->setBalanced(stanceBalance);
  model::JointAngles last = start.from ? start.from->q : body.standRad;
  plan.trajectory->push(last, start.from ? start.from->support : model::Support::Both);
  for (std::size_t k = 1; k < ticks.size(); ++k) {
    const double t = static_cast<double>(k) * kDt;
    const bool final = k + 1 == ticks.size();
    Posed p = poseFor(body, stand, ticks[k], {com.x[k].x(), com.y[k].x()});
    if (!p.legs.reachable()) return refuse(plan, unreachable(p.legs, t)), false;
    if (final) p.q = body.standRad;  // where the settle has brought it, exactly
    d.maxComErrorM = std::max(d.maxComErrorM, p.comErrorM);
    d.maxSoleYawErrorRad =
        std::max(d.maxSoleYawErrorRad, std::abs(p.legs.otherLeg.soleYawErrorRad));
    judgeZmp(body, com, ticks[k], k, d);
    if (!judgeSpeed(body, last, p.q, d)) {
      plan.speedRefused = true;
      return refuse(plan, fmt::format("walk: at t = {:.3f} s {} would move {:.2f}× as fast as "
                                      "allowed (motion.yaml safety.speed_fraction)",
                                      t, lola::name(d.fastestJoint), d.maxSpeedRatio)),
             false;
    }
    plan.trajectory->push(p.q, ticks[k].support);  // fits: planOnce checked the ticks' count
    last = p.q;
  }
  return true;
}

/// The boundary before step i of `plan` (whose schedule put it at `tick`).
WalkBoundary boundaryAt(const WalkPlan& plan, const ScheduleStart& start, const ComPath& com,
                        std::size_t i, std::size_t tick) {
  const std::vector<Footstep>& steps = plan.footsteps.steps;
  const Footstep& step = steps[i];
  WalkBoundary b;
  b.tick = tick;
  b.steps.feet[model::sideIndex(step.swing)] = step.from;
  b.steps.feet[model::sideIndex(model::otherSide(step.swing))] = step.support;
  if (i > 0) {
    b.steps.frame = steps[i - 1].frame;
    b.steps.lastSwing = steps[i - 1].swing;
    b.steps.velocity = steps[i - 1].velocity;
  } else if (start.from != nullptr) {
    b.steps.frame = start.from->steps.frame;
    b.steps.lastSwing = start.from->steps.lastSwing;
    b.steps.velocity = start.from->steps.velocity;
  } else {
    b.steps.lastSwing = model::otherSide(step.swing);
  }
  b.comX = com.x[tick];
  b.comY = com.y[tick];
  b.q = (*plan.trajectory)[tick];
  b.support = plan.trajectory->support(tick);
  return b;
}

/// The footsteps of `request` from `start`.
FootstepPlan footstepsFrom(const WalkConfig& config, const ScheduleStart& start,
                           const WalkRequest& request) {
  if (start.from == nullptr) return planFootsteps(request, config, start.stand.soles);
  return continueFootsteps(request, config, start.stand.soles, start.from->steps);
}

WalkPlan planOnce(const WalkBody& body, const WalkConfig& config, const WalkRequest& request,
                  const WalkBoundary* from) {
  WalkPlan plan;
  plan.request = request;
  std::string why = requestRefusal(request, config);
  if (why.empty() && from != nullptr && request.to)
    why = "walk: a walk-to does not continue a walk";
  if (!why.empty()) {
    refuse(plan, std::move(why));
    return plan;
  }
  const StandFrame stand = standFrame(body);
  const ScheduleStart start{stand, from};
  plan.footsteps = footstepsFrom(config, start, request);
  std::vector<std::size_t> atStep;
  const std::vector<TickPlan> ticks = scheduleOf(body, config, start, plan.footsteps, atStep);
  if (ticks.size() > model::JointTrajectory::kCapacity) {
    refuse(plan, fmt::format("walk: {} ticks do not fit in a trajectory ({}); {}", ticks.size(),
                             model::JointTrajectory::kCapacity,
                             request.to ? "walk to a nearer pose"
                                        : fmt::format("ask for less than {} s", request.forS)));
    return plan;
  }
  const ComPath com = comPathOf(config, start, ticks);
  plan.diagnostics.ticks = ticks.size();
  plan.diagnostics.durationS = static_cast<double>(ticks.size()) * kDt;
  if (!buildTrajectory(body, start, ticks, com, config.stanceBalance, plan)) return plan;
  if (plan.diagnostics.minZmpMarginM < 0.0) {
    refuse(plan, fmt::format("walk: the planned ZMP leaves the support sole by {:.1f} mm",
                             -1e3 * plan.diagnostics.minZmpMarginM));
    return plan;
  }
  for (std::size_t i = 0; i < atStep.size(); ++i)
    plan.boundaries.push_back(boundaryAt(plan, start, com, i, atStep[i]));
  plan.accepted = true;
  return plan;
}

/// A velocity for a time, or the pose walked to and at what share of the limits.
nlohmann::json requestJson(const WalkRequest& r) {
  if (r.to) {
    return {{"to", {r.to->x, r.to->y, r.to->yaw * 180.0 / std::numbers::pi}},
            {"speed_share", r.toSpeedShare}};
  }
  return {{"vx_mps", r.vxMps},
          {"vy_mps", r.vyMps},
          {"omega_rad_per_s", r.omegaRadPerS},
          {"for_s", r.forS}};
}

}  // namespace

/// A walk-to's steps are planned at kWalkToShares[0] of the limits' ellipse: a long walk-to at
/// the whole ellipse (1.5 m, 0.5 m, −60°: joints at 91 %) fell in the physics body after 8.5 s.
/// Where a joint would still be too fast (the ellipse is set per speed, not for every mix), the
/// steps are planned smaller.
constexpr std::array<double, 3> kWalkToShares{0.8, 0.65, 0.5};

WalkPlan planWalk(const WalkBody& body, const WalkConfig& config, const WalkRequest& request) {
  if (!request.to) return planOnce(body, config, request, nullptr);
  WalkPlan plan;
  for (double share : kWalkToShares) {
    WalkRequest smaller = request;
    smaller.toSpeedShare = share;
    plan = planOnce(body, config, smaller, nullptr);
    if (plan.accepted || !plan.speedRefused) return plan;
  }
  return plan;
}

WalkPlan planWalkOn(const WalkBody& body, const WalkConfig& config, const WalkBoundary& from,
                    const WalkRequest& request) {
  return planOnce(body, config, request, &from);
}

nlohmann::json walkSummary(const WalkPlan& plan) {
  const WalkDiagnostics& d = plan.diagnostics;
  const GroundPose o = plan.odometry();
  nlohmann::json j{
      {"accepted", plan.accepted},
      {"message", plan.message},
      {"request", requestJson(plan.request)},
      {"steps", plan.footsteps.steps.size()},
      {"ticks", d.ticks},
      {"duration_s", d.durationS},
      {"odometry", {o.x, o.y, o.yaw * 180.0 / std::numbers::pi}},
      {"max_speed_ratio", d.maxSpeedRatio},
      {"fastest_joint", lola::name(d.fastestJoint)},
      {"max_zmp_error_m", d.maxZmpErrorM},
      {"min_zmp_margin_m",
       std::isfinite(d.minZmpMarginM) ? nlohmann::json(d.minZmpMarginM) : nlohmann::json(nullptr)},
      {"max_com_error_m", d.maxComErrorM},
      {"max_sole_yaw_error_rad", d.maxSoleYawErrorRad},
  };
  return j;
}

}  // namespace naokick::walk

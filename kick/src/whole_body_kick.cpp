#include "naokick/kick/whole_body_kick.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <optional>

#include "kick_judge.hpp"
#include "naokick/kick/ball_clearance.hpp"
#include "naokick/kick/servo_lead.hpp"
#include "naokick/kick/sole_clearance.hpp"
#include "naokick/kick/swing_torque.hpp"
#include "naokick/kick/zmp.hpp"
#include "naokick/model/center_of_mass.hpp"
#include "naokick/model/leg_ik.hpp"
#include "naokick/model/minimum_jerk.hpp"
#include "naokick/model/rotation.hpp"
#include "naokick/model/support_polygon.hpp"

namespace naokick::kick {

namespace kin = model;
using Eigen::Isometry3d;
using Eigen::Vector3d;
using model::JointAngles;

std::string_view phaseName(Phase p) {
  switch (p) {
    case Phase::Incline:
      return "incline";
    case Phase::Traction:
      return "traction";
    case Phase::Kick:
      return "kick";
    case Phase::WrapUp:
      return "wrap-up";
    case Phase::Return:
      return "return";
  }
  return "?";
}

std::string_view refusalName(KickRefusal r) {
  switch (r) {
    case KickRefusal::None:
      return "none";
    case KickRefusal::Geometry:
      return "geometry";
    case KickRefusal::Unreachable:
      return "unreachable";
    case KickRefusal::ComMargin:
      return "com-margin";
    case KickRefusal::FootCollision:
      return "foot-collision";
    case KickRefusal::GroundContact:
      return "ground-contact";
    case KickRefusal::JointSpeed:
      return "joint-speed";
    case KickRefusal::ContactMiss:
      return "contact-miss";
    case KickRefusal::ZmpMargin:
      return "zmp-margin";
    case KickRefusal::SupportYaw:
      return "support-yaw";
    case KickRefusal::PassTooLong:
      return "pass-too-long";
    case KickRefusal::MotorTorque:
      return "motor-torque";
    case KickRefusal::TooLong:
      return "too-long";
    case KickRefusal::BallInFoot:
      return "ball-in-foot";
  }
  return "?";
}

KickShape defaultShape(const KickConfig& config) {
  KickShape s;
  s.startOffsetAlongKUpM = config.startOffsetAlongKUpM;
  s.endOffsetAlongKUpM = config.endOffsetAlongKUpM;
  return s;
}

namespace {

using lola::kCycleS;
/// The counter-swinging arms stop this short of their ShoulderPitch limits.
constexpr double kArmLimitSlackRad = 0.05;

/// A pose blended from a to b by s ∈ [0, 1] (position lerp, rotation slerp).
Isometry3d blend(const Isometry3d& a, const Isometry3d& b, double sPosition, double sRotation) {
  Isometry3d out = Isometry3d::Identity();
  out.translation() = a.translation() + sPosition * (b.translation() - a.translation());
  const Eigen::Quaterniond qa(a.linear());
  const Eigen::Quaterniond qb(b.linear());
  out.linear() = qa.slerp(sRotation, qb).toRotationMatrix();
  return out;
}

/// Everything fixed for one kick: the stand, the feet, who supports, the CoM target.
struct KickFrame {
  const KickBody& body;
  const KickConfig& config;
  Side swing;
  Side support;
  Isometry3d torsoAtStand;  // torso in {R}
  Isometry3d supportSole;   // in {R}, fixed
  Isometry3d swingSoleAtStand;
  Vector3d comTarget;             // in {R}, on the ground
  Eigen::Matrix3d torsoRotation;  // in single support
  double torsoHeightM = 0.0;
  double kickPitchRadPerM = 0.0;  // KickShape::kickPitchRadPerM
  double armSwingRadPerM = 0.0;   // KickShape::armSwingRadPerM
  UpperBody upper;                // torso and head as one mass point
  SupportPolygon bothSoles;       // both feet down at their stand places
  double yawArmM = 0.0;           // vertical moment the support sole holds per newton
};

/// The robot's pose for a torso pose and both soles, by the coupled leg IK.
struct Pose {
  JointAngles q;
  Isometry3d torso;
  bool reachable = false;
  double missM = 0.0;
  std::string why;  // filled only when unreachable and asked for
  double swingYawErrorRad = 0.0;
};

/// The arms' counter-swing: the swing side's ShoulderPitch back by `armSwingRad` (kept inside
/// its limit), the support side's forward by as much; 0 is the stand.
void swingArms(const KickFrame& f, double armSwingRad, JointAngles& q) {
  if (armSwingRad == 0.0) return;
  using lola::Joint;
  const bool rightSwings = f.swing == Side::Right;
  const Joint back = rightSwings ? Joint::RShoulderPitch : Joint::LShoulderPitch;
  const Joint forward = rightSwings ? Joint::LShoulderPitch : Joint::RShoulderPitch;
  const auto& backLimit = f.body.robot.limits[lola::index(back)];
  const auto& forwardLimit = f.body.robot.limits[lola::index(forward)];
  q[back] = std::min(q[back] + armSwingRad, backLimit.maxRad - kArmLimitSlackRad);
  q[forward] = std::max(q[forward] - armSwingRad, forwardLimit.minRad + kArmLimitSlackRad);
}

Pose legsFor(const KickFrame& f, const Isometry3d& torso, const Isometry3d& swingSole, bool explain,
             double armSwingRad = 0.0) {
  Pose p;
  p.torso = torso;
  p.q = f.body.standRad;
  swingArms(f, armSwingRad, p.q);
  const Isometry3d inv = torso.inverse(Eigen::Isometry);
  const Isometry3d left = inv * (f.swing == Side::Left ? swingSole : f.supportSole);
  const Isometry3d right = inv * (f.swing == Side::Right ? swingSole : f.supportSole);
  const kin::LegsIkResult legs =
      kin::solveLegsIk(f.body.robot.model, f.body.robot.limits, left, right, f.support);
  legs.writeTo(p.q);
  p.reachable = legs.reachable();
  p.swingYawErrorRad = legs.otherLeg.soleYawErrorRad;
  if (!p.reachable) {
    const kin::LegIkResult& bad = legs.supportLeg.reachable() ? legs.otherLeg : legs.supportLeg;
    // How far the nearest pose misses: metres, plus 5 cm per radian past a limit (the same
    // scale the joint slack is scored with, so the score is continuous across the limit).
    p.missM = std::max(bad.positionErrorM + bad.limitExcessRad * judge::kJointScoreMPerRad, 1e-6);
    if (explain) {
      p.why = kin::describe(bad, legs.supportLeg.reachable() ? f.swing : f.support);
    }
  }
  return p;
}

/// Single support: the torso (rotation and height fixed) shifted until the CoM is on target.
Pose balancedPose(const KickFrame& f, const Isometry3d& swingSole, Eigen::Vector2d& torsoXY,
                  bool explain, double armSwingRad = 0.0) {
  Pose p;
  // Newton-like steps on each axis: the CoM moves by `gain` per metre of torso shift (the swing
  // leg moves with the torso, the support leg does not), measured from the last step.
  Eigen::Vector2d gain(1.0, 1.0);
  Eigen::Vector2d prevErr = Eigen::Vector2d::Zero();
  Eigen::Vector2d prevXY = torsoXY;
  for (int it = 0; it < 40; ++it) {
    Isometry3d torso = Isometry3d::Identity();
    torso.linear() = f.torsoRotation;
    torso.translation() = Vector3d(torsoXY.x(), torsoXY.y(), f.torsoHeightM);
    p = legsFor(f, torso, swingSole, explain && it > 0, armSwingRad);
    const Vector3d com = torso * kin::comInTorso(f.body.robot.model, p.q);
    const Eigen::Vector2d err = com.head<2>() - f.comTarget.head<2>();
    if (err.norm() < 1e-9) break;
    if (it > 0) {
      for (int k = 0; k < 2; ++k) {
        const double dx = torsoXY[k] - prevXY[k];
        if (std::abs(dx) > 1e-12) gain[k] = std::clamp((err[k] - prevErr[k]) / dx, 0.3, 1.5);
      }
    }
    prevErr = err;
    prevXY = torsoXY;
    torsoXY -= err.cwiseQuotient(gain);
  }
  if (explain && !p.reachable && p.why.empty()) {
    p = legsFor(f, p.torso, swingSole, true, armSwingRad);
  }
  return p;
}

/// The state of a trajectory being built and judged.
struct Builder {
  Builder(const KickFrame& frame, std::size_t everyNth, bool keepPoses, KickPlanResult& result)
      : f(frame), stride(everyNth), keep(keepPoses), out(result) {}
  const KickFrame& f;
  std::size_t stride;
  bool keep;  // build the trajectory and the path (the verifying pass), not just the figures
  KickPlanResult& out;
  std::size_t tick = 0;
  JointAngles last;
  bool haveLast = false;
  std::size_t sinceLast = 1;  // ticks since the last computed pose (> 1 only while searching)
  /// Unreachable poses do not stop the build: the nearest pose is used and the worst miss kept,
  /// so that an unreachable shape still gets a graded score.
  double worstMissM = 0.0;
  std::string worstWhy;
  double reachScoreM = std::numeric_limits<double>::max();

  bool failed() const { return out.reason != KickRefusal::None; }
  bool unreachable() const { return worstMissM > 0.0; }

  /// While searching (stride > 1) only every stride-th tick of a phase and its last one are
  /// computed (in the phases the table marks `Strided`: all but the kick, whose joints are the
  /// fastest and sole the lowest, and which holds t_k); the others are skipped and the speed
  /// judged over the gap.
  bool wants(std::size_t i, std::size_t n) const {
    return stride == 1 || i % stride == 0 || i == n;
  }
  void skip() {
    ++tick;
    ++sinceLast;
  }

  void refuse(KickRefusal r, std::string text, double missM) {
    if (failed()) return;
    out.reason = r;
    out.message = std::move(text);
    out.kick.diagnostics.score = -1.0 - missM;
    out.kick.diagnostics.searchScore = out.kick.diagnostics.score;
  }

  /// Records one tick's pose; `singleSupport` turns on the balance and clearance checks.
  void add(const Pose& p, Phase phase, bool singleSupport, bool midSwing) {
    if (failed()) return;
    if (!p.reachable) noteMiss(p, phase);
    judgeJointSlack(p);
    if (singleSupport) judgeSingleSupport(p, phase, midSwing);
    if (haveLast) judgeSpeed(p);
    judgeDynamics(p, singleSupport);
    last = p.q;
    haveLast = true;
    sinceLast = 1;
    if (keep && !keepPose(p, singleSupport)) return;
    ++tick;
  }

 private:
  void noteMiss(const Pose& p, Phase phase) {
    reachScoreM = std::min(reachScoreM, -p.missM);
    if (p.missM > worstMissM) {
      worstMissM = p.missM;
      worstWhy = fmt::format("{} at t = {:.3f} s: {}", phaseName(phase),
                             static_cast<double>(tick) * kCycleS,
                             p.why.empty() ? "a leg cannot reach its sole" : p.why);
    }
  }

  void judgeJointSlack(const Pose& p) {
    KickDiagnostics& d = out.kick.diagnostics;
    for (std::size_t i = lola::index(lola::Joint::LHipYawPitch);
         i <= lola::index(lola::Joint::RAnkleRoll); ++i) {
      const auto& l = f.body.robot.limits[i];
      const double slack = std::min(p.q[i] - l.minRad, l.maxRad - p.q[i]);
      if (slack < d.minJointSlackRad) {
        d.minJointSlackRad = slack;
        d.tightestJoint = static_cast<lola::Joint>(i);
      }
      if (p.reachable) reachScoreM = std::min(reachScoreM, judge::kJointScoreMPerRad * slack);
    }
  }

  /// On one foot: the CoM over the support sole, the soles apart and, mid-swing, the swing sole
  /// above the ground.
  void judgeSingleSupport(const Pose& p, Phase phase, bool midSwing) {
    KickDiagnostics& d = out.kick.diagnostics;
    const kin::RobotModel& m = f.body.robot.model;
    const Vector3d com = p.torso * kin::comInTorso(m, p.q);
    const Vector3d inSole = f.supportSole.inverse(Eigen::Isometry) * com;
    d.minComMarginM =
        std::min(d.minComMarginM, kin::soleEdgeMarginM(m.sole, f.support, inSole.head<2>()));
    const Isometry3d swingActual =
        p.torso * kin::soleInTorso(m, f.swing, kin::legAngles(p.q, f.swing));
    d.minSoleGapM =
        std::min(d.minSoleGapM, soleGapM(m.sole, f.support, f.supportSole, f.swing, swingActual));
    if (!midSwing) return;
    const double h = soleHeightAboveGroundM(m.sole, f.swing, swingActual);
    if (h < d.minGroundClearanceM) {
      d.minGroundClearanceM = h;
      d.lowestSwingTick = tick;
    }
    if (phase == Phase::Kick) d.minKickGroundClearanceM = std::min(d.minKickGroundClearanceM, h);
  }

  /// The last two computed poses as mass points, their times and whether each stood on one foot:
  /// the ZMP of the middle one of three is judged when it did.
  std::array<MassPoints, 2> recent{};
  std::array<double, 2> recentT{};
  std::array<bool, 2> recentSingle{};
  std::size_t recentCount = 0;

  void judgeDynamics(const Pose& p, bool singleSupport) {
    const MassPoints now = massPointsOf(f.body.robot.model, f.upper, p.torso, p.q);
    const double t = static_cast<double>(tick) * kCycleS;
    if (recentCount == 2) {
      const ZmpSample z = zmpAt(recent[0], recentT[0], recent[1], recentT[1], now, t);
      if (recentSingle[1]) {
        judgeZmp(z, recentT[1]);
      } else {
        noteZmpMargin(polygonMarginM(f.bothSoles, z.zmpM), recentT[1]);
      }
    }
    judgeSwingMotors(p, t);
    recent[0] = recent[1];
    recentT[0] = recentT[1];
    recentSingle[0] = recentSingle[1];
    recent[1] = now;
    recentT[1] = t;
    recentSingle[1] = singleSupport;
    recentCount = std::min<std::size_t>(recentCount + 1, 2);
  }

  /// The swing leg's last two states: its motors' load is judged at the middle one of three
  /// while the foot is in the air (on the ground the floor carries it).
  std::array<LegState, 2> recentSwing{};

  void judgeSwingMotors(const Pose& p, double t) {
    const LegState now = legStateOf(f.body.robot.model, f.swing, p.torso, p.q);
    if (recentCount == 2 && recentSingle[1]) {
      const LegTorques lt =
          legTorquesAt(f.body.robot.model, f.body.robot.limits, f.swing, recentSwing[0], recentT[0],
                       recentSwing[1], recentT[1], now, t);
      noteMotorLoad(lt, recentT[1]);
    }
    recentSwing[0] = recentSwing[1];
    recentSwing[1] = now;
  }

  void noteMotorLoad(const LegTorques& lt, double t) {
    KickDiagnostics& d = out.kick.diagnostics;
    for (std::size_t i = 1; i < model::kLegJointCount; ++i) {
      if (lt.load[i] <= d.maxMotorLoad) continue;
      d.maxMotorLoad = lt.load[i];
      d.motorLoadJoint = model::lolaJoint(f.swing, static_cast<model::LegJoint>(i));
      d.motorLoadTorqueNm = lt.torqueNm[i];
      d.motorLoadSpeedRadPerS = lt.speedRadPerS[i];
      d.motorLoadTimeS = t;
    }
  }

  /// The ZMP's margin to what supports the body at time t: the support sole, or both.
  void noteZmpMargin(double marginM, double t) {
    KickDiagnostics& d = out.kick.diagnostics;
    if (marginM < d.minZmpMarginM) {
      d.minZmpMarginM = marginM;
      d.zmpWorstTimeS = t;
    }
  }

  void judgeZmp(const ZmpSample& z, double t) {
    KickDiagnostics& d = out.kick.diagnostics;
    const Vector3d inSole =
        f.supportSole.inverse(Eigen::Isometry) * Vector3d(z.zmpM.x(), z.zmpM.y(), 0.0);
    noteZmpMargin(kin::soleEdgeMarginM(f.body.robot.model.sole, f.support, inSole.head<2>()), t);
    // The previous tick's pose (the middle of the three): where its CoP should be.
    if (keep && tick > 0) out.kick.trajectory->setZmpInSupportSole(tick - 1, inSole.head<2>());
    const double yawArm = std::abs(z.yawMomentNm) / std::max(z.normalForceN, 1e-6);
    if (yawArm > d.maxYawArmM) {
      d.maxYawArmM = yawArm;
      d.maxYawMomentNm = std::abs(z.yawMomentNm);
    }
  }

  /// Every joint's step from the last computed pose against what it may move in the ticks since.
  void judgeSpeed(const Pose& p) {
    KickDiagnostics& d = out.kick.diagnostics;
    for (std::size_t i = 0; i < lola::kJointCount; ++i) {
      const double allowed =
          f.body.robot.limits[i].maxStepRad(f.body.speedFraction, static_cast<double>(sinceLast));
      const double ratio = std::abs(p.q[i] - last[i]) / allowed;
      if (ratio > d.maxSpeedRatio) {
        d.maxSpeedRatio = ratio;
        d.fastestJoint = static_cast<lola::Joint>(i);
      }
    }
  }

  /// Appends the pose to the trajectory and its contact point to the path; false (and refused)
  /// when the trajectory is full.
  bool keepPose(const Pose& p, bool singleSupport) {
    const model::Support support =
        singleSupport ? model::supportOn(f.support) : model::Support::Both;
    if (!out.kick.trajectory->push(p.q, support)) {
      refuse(KickRefusal::TooLong,
             fmt::format("the kick needs more than {} ticks", model::JointTrajectory::kCapacity),
             0.0);
      return false;
    }
    const Isometry3d swingActual =
        p.torso * kin::soleInTorso(f.body.robot.model, f.swing, kin::legAngles(p.q, f.swing));
    out.kick.contactPointPathInRobot.push_back(swingActual *
                                               out.kick.geometry.footContact.contactInSoleM);
    return true;
  }
};

/// The ticks each phase lasts: whole ticks, so that a tick lands on t_k.
struct PhaseTicks {
  std::size_t incline = 0;  // return lasts as long
  std::size_t traction = 0;
  std::size_t toContact = 0;     // the kick phase up to t_k …
  std::size_t afterContact = 0;  // … and after it
  std::size_t wrapUp = 0;
  [[nodiscard]] std::size_t kick() const { return toContact + afterContact; }
};

/// The swing sole turns over the last three quarters of traction (it lifts clear of the ground
/// first) and over the first three quarters of wrap-up (it is flat before it lands).
constexpr double kTractionTurnStart = 0.25;
constexpr double kWrapUpTurnEnd = 0.75;
/// The swing sole's extra height mid-traction and mid-wrap-up, per metre of foot clearance.
constexpr double kLiftPerFootClearance = 2.0;

/// What the phases' poses are made of. Read: the frame, the plan and the poses the phases start
/// and end at. Carried from tick to tick: the torso's place (each balanced pose starts its search
/// where the last one found the balance) and the kick phase's range of the swing sole's yaw.
struct PhaseState {
  const KickFrame& f;
  const KickGeometryPlan& g;
  KickDiagnostics& d;
  bool explain = false;  // say why a pose is unreachable (the verifying pass)
  PhaseTicks ticks;
  Vector3d offsetInRobot;   // R_sole · ˢp_c: from the swing sole to its contact point
  Pose stand;               // the first and the last tick
  Isometry3d swingStart;    // the swing sole at p_Rc,0: traction's end, the kick's start
  Isometry3d swingEnd;      // … at p_Rc,f: the kick's end, wrap-up's start
  double liftM = 0.0;       // extra height mid-traction and mid-wrap-up
  Eigen::Vector2d torsoXY;  // the single-support torso's place, carried from tick to tick
  Pose settled;             // single support with the swing foot still down: incline's end
  double yawLowRad = std::numeric_limits<double>::max();
  double yawHighRad = -std::numeric_limits<double>::max();
};

/// The swing sole in the kick phase with its contact point at `contactPoint`: turned from its
/// contact orientation about its own y axis by κ per metre along K from p_Bc (toe down behind
/// the ball), pivoting about the contact point. At p_Bc it is the contact pose itself.
Isometry3d kickSolePose(const KickFrame& f, const KickGeometryPlan& g,
                        const Vector3d& offsetInRobot, const Vector3d& contactPoint) {
  const double alongK = (contactPoint - g.ballContactInRobotM).dot(g.kickDirectionInRobot);
  const Eigen::Matrix3d atContact = g.swingSoleRotationInRobot;
  const Eigen::Matrix3d turn = kin::rotY(-f.kickPitchRadPerM * alongK);
  Isometry3d sole = Isometry3d::Identity();
  sole.linear() = atContact * turn * atContact.transpose();
  // The offset R·ˢp_c turns with the sole; the contact point stays on its path.
  sole.translation() = contactPoint - sole.linear() * offsetInRobot;
  sole.linear() = sole.linear() * atContact;
  return sole;
}

/// Incline: the torso from the stand to the settled single-support pose, both feet down. Its
/// tick 0 is the stand itself.
Pose inclinePose(PhaseState& st, std::size_t i, std::size_t n) {
  if (i == 0) return st.stand;
  const double s = model::minimumJerk(static_cast<double>(i) / static_cast<double>(n));
  return legsFor(st.f, blend(st.f.torsoAtStand, st.settled.torso, s, s), st.f.swingSoleAtStand,
                 st.explain);
}

/// Traction: the swing sole from the ground to p_Rc,0 (lifting first, turning later).
Pose tractionPose(PhaseState& st, std::size_t i, std::size_t n) {
  const double s = static_cast<double>(i) / static_cast<double>(n);
  const double turn = (s - kTractionTurnStart) / (1.0 - kTractionTurnStart);
  Isometry3d sole = blend(st.f.swingSoleAtStand, st.swingStart, model::minimumJerk(s),
                          model::minimumJerk(std::clamp(turn, 0.0, 1.0)));
  sole.translation().z() += st.liftM * model::liftBump(s);
  return balancedPose(st.f, sole, st.torsoXY, st.explain);
}

/// The arms' counter-swing with the contact point at `contact`: in proportion to how far it has
/// come along K since the kick phase began (KickShape::armSwingRadPerM).
double armSwingAt(const PhaseState& st, const Vector3d& contact) {
  return st.f.armSwingRadPerM * (contact - st.g.startInRobotM).dot(st.g.kickDirectionInRobot);
}

/// Kick: the contact point along q1 to p_Bc at t_k, then along q2; the sole pitching about it
/// (KickShape::kickPitchRadPerM).
Pose kickPose(PhaseState& st, std::size_t i, std::size_t /*n*/) {
  const CubicSegments& seg = st.g.segments;
  const std::size_t nToContact = st.ticks.toContact;
  const double t = i <= nToContact
                       ? seg.toContactS * static_cast<double>(i) / static_cast<double>(nToContact)
                       : seg.toContactS + seg.afterContactS * static_cast<double>(i - nToContact) /
                                              static_cast<double>(st.ticks.afterContact);
  const Vector3d contact = positionAt(seg, t);
  return balancedPose(st.f, kickSolePose(st.f, st.g, st.offsetInRobot, contact), st.torsoXY,
                      st.explain, armSwingAt(st, contact));
}

/// The kick phase's records: the swing sole's yaw drift up to t_k; at t_k its tick, the shared
/// HipYawPitch's yaw cost, and how far the commanded joints' contact point and normal miss p_Bc
/// and K.
void recordKickTick(PhaseState& st, const Pose& p, std::size_t i, std::size_t tick) {
  KickDiagnostics& d = st.d;
  if (i <= st.ticks.toContact) {
    st.yawLowRad = std::min(st.yawLowRad, p.swingYawErrorRad);
    st.yawHighRad = std::max(st.yawHighRad, p.swingYawErrorRad);
    d.swingYawDriftRad = st.yawHighRad - st.yawLowRad;
  }
  if (i != st.ticks.toContact) return;
  const KickFrame& f = st.f;
  d.contactTick = tick;
  d.swingYawErrorRad = p.swingYawErrorRad;
  const Isometry3d actual =
      p.torso * kin::soleInTorso(f.body.robot.model, f.swing, kin::legAngles(p.q, f.swing));
  const FootContact fc =
      solveFootContact(f.body.robot.model.footFront.contour, f.swing, actual.linear(),
                       st.g.kickDirectionInRobot, f.config.contactHeightAboveSoleM);
  if (fc.ok()) {
    d.contactErrorM = (actual * fc.contactInSoleM - st.g.ballContactInRobotM).norm();
    d.contactNormalErrorRad = fc.normalToKickRad;
  } else {
    d.contactErrorM = 1.0;
    d.contactNormalErrorRad = std::numbers::pi;
  }
}

/// Wrap-up: the swing sole back down to its stand place (turning first, landing flat).
Pose wrapUpPose(PhaseState& st, std::size_t i, std::size_t n) {
  const double s = static_cast<double>(i) / static_cast<double>(n);
  Isometry3d sole = blend(st.swingEnd, st.f.swingSoleAtStand, model::minimumJerk(s),
                          model::minimumJerk(std::clamp(s / kWrapUpTurnEnd, 0.0, 1.0)));
  sole.translation().z() += st.liftM * model::liftBump(s);
  const double arms = armSwingAt(st, st.g.endInRobotM) * (1.0 - model::minimumJerk(s));
  return balancedPose(st.f, sole, st.torsoXY, st.explain, arms);
}

/// Return: the torso back to the stand, both feet down. Its last tick is the stand itself.
Pose returnPose(PhaseState& st, std::size_t i, std::size_t n) {
  if (i == n) return st.stand;
  const double s = model::minimumJerk(static_cast<double>(i) / static_cast<double>(n));
  Isometry3d settledTorso = st.settled.torso;
  settledTorso.translation().head<2>() = st.torsoXY;  // where wrap-up left it (≈ settled's)
  return legsFor(st.f, blend(settledTorso, st.f.torsoAtStand, s, s), st.f.swingSoleAtStand,
                 st.explain);
}

/// Which of a phase's ticks i = 1 … n a property holds on.
enum class OnTicks : std::uint8_t { None, Last, AllButLast, All };

bool holdsOn(OnTicks which, std::size_t i, std::size_t n) {
  switch (which) {
    case OnTicks::None:
      return false;
    case OnTicks::Last:
      return i == n;
    case OnTicks::AllButLast:
      return i < n;
    case OnTicks::All:
      return true;
  }
  return false;
}

/// While searching (stride > 1), which of a phase's ticks are computed: every stride-th and the
/// last (Builder::wants), or every one.
enum class WhileSearching : std::uint8_t { Strided, EveryTick };

/// One phase of the kick: its ticks, the pose at each, and which checks judge them.
struct PhaseRow {
  Phase phase;
  std::size_t ticks;      // n: the pose is asked for i = firstTick … n, with progress i / n
  std::size_t firstTick;  // 1, or 0 where the phase's first tick is the stand (incline)
  Pose (*pose)(PhaseState&, std::size_t i, std::size_t n);
  OnTicks singleSupport;  // on one foot: the CoM margin and the sole gap are judged
  OnTicks midSwing;       // … and the swing sole's ground clearance
  WhileSearching computed;
  /// What the phase records beyond the checks, given the pose and its trajectory index; or null.
  void (*record)(PhaseState&, const Pose&, std::size_t i, std::size_t tick);
};

/// The kick, phase by phase. The last incline tick already stands on one foot (the CoM is over
/// the support sole); wrap-up's last tick, the touch-down, is not judged for ground clearance;
/// the kick phase, the fastest and the lowest, is computed at every tick even while searching.
std::array<PhaseRow, kPhaseCount> phaseTable(const PhaseTicks& n) {
  using enum OnTicks;
  using enum WhileSearching;
  // clang-format off
  return {{
    // phase          ticks       i0 pose          single mid-swing   searching  record
    {Phase::Incline,  n.incline,  0, inclinePose,  Last,  None,       Strided,   nullptr},
    {Phase::Traction, n.traction, 1, tractionPose, All,   All,        Strided,   nullptr},
    {Phase::Kick,     n.kick(),   1, kickPose,     All,   All,        EveryTick, recordKickTick},
    {Phase::WrapUp,   n.wrapUp,   1, wrapUpPose,   All,   AllButLast, Strided,   nullptr},
    {Phase::Return,   n.incline,  1, returnPose,   None,  None,       Strided,   nullptr},
  }};
  // clang-format on
}

/// The phases' shared state at the kick's start: the stand, the swing sole at p_Rc,0 and p_Rc,f,
/// and the settled single-support pose incline ends on (which places the torso for traction).
PhaseState startPhases(const KickFrame& f, KickPlanResult& out, bool explain,
                       const Vector3d& offsetInRobot) {
  const KickGeometryPlan& g = out.kick.geometry;
  const KickConfig& c = f.config;
  Pose stand;
  stand.q = f.body.standRad;
  stand.torso = f.torsoAtStand;
  stand.reachable = true;
  const Isometry3d swingStart = kickSolePose(f, g, offsetInRobot, g.startInRobotM);
  const Isometry3d swingEnd = kickSolePose(f, g, offsetInRobot, g.endInRobotM);
  Eigen::Vector2d torsoXY = f.torsoAtStand.translation().head<2>();
  const Pose settled = balancedPose(f, f.swingSoleAtStand, torsoXY, explain);
  return {.f = f,
          .g = g,
          .d = out.kick.diagnostics,
          .explain = explain,
          .ticks = {.incline = lola::cyclesIn(c.inclineS),
                    .traction = lola::cyclesIn(c.tractionS),
                    .toContact = lola::cyclesIn(g.segments.toContactS),
                    .afterContact = lola::cyclesIn(g.segments.afterContactS),
                    .wrapUp = lola::cyclesIn(c.wrapUpS)},
          .offsetInRobot = offsetInRobot,
          .stand = stand,
          .swingStart = swingStart,
          .swingEnd = swingEnd,
          .liftM = std::max(0.0, c.footClearanceM * kLiftPerFootClearance),
          .torsoXY = torsoXY,
          .settled = settled};
}

/// The built kick judged against the requirements: its score, and its refusal if it fails one.
void judge(const Builder& b, const KickConfig& c, KickPlanResult& out) {
  KickDiagnostics& d = out.kick.diagnostics;
  d.worstMissM = b.worstMissM;
  const judge::Margins m = judge::marginsOf(d, c, b.reachScoreM, b.f.yawArmM);
  judge::score(m, d);
  out.reason = judge::refusalFor(m, d, b.unreachable());
  out.message = judge::refusalMessage(out.reason, d, c, b.worstWhy, b.f.yawArmM);
}

/// Builds and judges the whole kick once, with the swing sole's contact offset `offsetInRobot`
/// (R_sole · ˢp_c) used to place the sole on the contact point's path.
void buildKick(const KickFrame& f, KickPlanResult& out, std::size_t stride, bool keep,
               const Vector3d& offsetInRobot) {
  KickDiagnostics& d = out.kick.diagnostics;
  d = KickDiagnostics{};
  d.minComMarginM = d.minSoleGapM = d.minGroundClearanceM = d.minKickGroundClearanceM =
      d.minJointSlackRad = d.minZmpMarginM = std::numeric_limits<double>::max();
  d.maxSpeedRatio = 0.0;
  out.reason = KickRefusal::None;
  out.message.clear();
  if (keep) {
    out.kick.trajectory->clear();
    out.kick.contactPointPathInRobot.clear();
  }
  Builder b(f, stride, keep, out);
  PhaseState st = startPhases(f, out, stride == 1, offsetInRobot);

  for (const PhaseRow& row : phaseTable(st.ticks)) {
    d.phaseStart[static_cast<std::size_t>(row.phase)] = b.tick;
    for (std::size_t i = row.firstTick; i <= row.ticks && !b.failed(); ++i) {
      if (row.computed == WhileSearching::Strided && !b.wants(i, row.ticks)) {
        b.skip();
        continue;
      }
      const Pose p = row.pose(st, i, row.ticks);
      if (row.record != nullptr) row.record(st, p, i, b.tick);
      b.add(p, row.phase, holdsOn(row.singleSupport, i, row.ticks),
            holdsOn(row.midSwing, i, row.ticks));
    }
  }
  d.ticks = b.tick;
  d.contactSpeedMps = out.kick.geometry.contactSpeedMps;
  d.expectedBallSpeedMps = f.config.ball.launchSpeedMps(d.contactSpeedMps);
  d.expectedDistanceM = f.config.ball.distanceM(d.contactSpeedMps);
  if (!b.failed()) judge(b, f.config, out);
}

/// The swing sole's orientation in the air. Roll positive lifts the inner edge: for the right
/// foot (inner side +y) that is a roll about −x, so the sign follows the side.
Eigen::Matrix3d swingSoleRotation(const KickShape& shape, Side swing) {
  const double s = kin::sideSign(swing);
  return kin::rotZ(0.0) * kin::rotY(shape.swingPitchRad) * kin::rotX(s * shape.swingRollRad);
}

/// The geometry (θ, leg, p_Bc, cubics) for this shape's via points, the contact solved for the
/// sole's orientation in the air.
KickGeometryResult geometryFor(const kin::RobotModel& m, const KickConfig& config,
                               const KickRequest& request, const KickShape& shape,
                               const Eigen::Matrix3d& swingRotation) {
  KickFreeParameters free = defaultFreeParameters(config, m.stand.feetApartM);
  free.startOffsetAlongKUpM = shape.startOffsetAlongKUpM;
  free.endOffsetAlongKUpM = shape.endOffsetAlongKUpM;
  // Whole ticks to contact and after it, so that a tick lands on t_k.
  free.toContactS = static_cast<double>(lola::cyclesIn(config.toContactS)) * kCycleS;
  free.afterContactS = static_cast<double>(lola::cyclesIn(config.afterContactS)) * kCycleS;
  free.swingSoleRotationInRobot = swingRotation;
  KickGeometryResult out = planKickGeometry(m.footFront.contour, config, request.ballInRobotM,
                                            request.targetInRobotM, free);
  if (!out.ok() || request.passDistanceM <= 0.0 || out.plan.contactSpeedMps <= 0.0) return out;
  // A pass: the cubics are linear in the via points' offsets from p_Bc, so scaling both scales
  // the contact velocity by as much; the shape keeps its path's form.
  const double scale =
      config.ball.contactSpeedForMps(request.passDistanceM) / out.plan.contactSpeedMps;
  free.startOffsetAlongKUpM *= scale;
  free.endOffsetAlongKUpM *= scale;
  return planKickGeometry(m.footFront.contour, config, request.ballInRobotM, request.targetInRobotM,
                          free);
}

/// A kick refused before any pose is built scores below every built one.
constexpr double kRefusedBeforePosesScore = -10.0;

void refuseBeforePoses(KickPlanResult& out, KickRefusal reason, std::string message) {
  out.reason = reason;
  out.message = std::move(message);
  out.kick.diagnostics.score = kRefusedBeforePosesScore;
  out.kick.diagnostics.searchScore = kRefusedBeforePosesScore;
}

/// A ball the robot stands in (deeper than this) is not kicked from here; the step search may
/// find a stance.
constexpr double kBallInFootToleranceM = 0.0005;

/// The refusal's text for a ball inside a standing foot, or nothing when it lies clear.
std::optional<std::string> ballInFootMessage(const kin::RobotModel& m, const KickConfig& config,
                                             const Vector3d& ballInRobotM) {
  const BallInFoot inFoot = ballInStandingFeet(config, m, ballInRobotM.head<2>());
  if (inFoot.depthM > kBallInFootToleranceM) {
    return fmt::format("the ball at ({:.3f}, {:.3f}) is {:.1f} mm inside the standing {} foot",
                       ballInRobotM.x(), ballInRobotM.y(), inFoot.depthM * 1000.0,
                       inFoot.foot == Side::Right ? "right" : "left");
  }
  return std::nullopt;
}

/// The stand, the soles and the single-support targets of the shape: everything a build reads.
KickFrame kickFrame(const KickBody& body, const KickConfig& config, Side swing,
                    const KickShape& shape) {
  const kin::RobotModel& m = body.robot.model;
  const JointAngles& stand = body.standRad;
  const Isometry3d torsoAtStand = kin::robotFrameInTorso(m, stand).inverse(Eigen::Isometry);
  KickFrame f{body,
              config,
              swing,
              kin::otherSide(swing),
              torsoAtStand,
              Isometry3d::Identity(),
              Isometry3d::Identity(),
              Vector3d::Zero(),
              Eigen::Matrix3d::Identity(),
              0.0,
              0.0,
              0.0,
              UpperBody{},
              SupportPolygon{},
              0.0};
  f.supportSole = torsoAtStand * kin::soleInTorso(m, f.support, kin::legAngles(stand, f.support));
  f.swingSoleAtStand = torsoAtStand * kin::soleInTorso(m, f.swing, kin::legAngles(stand, f.swing));
  const Eigen::Vector2d centre = m.sole.centreInSoleM(f.support);
  const double inward =
      -kin::sideSign(f.support);  // toward the swing foot, in the support sole's y
  f.comTarget = f.supportSole * Vector3d(centre.x() + shape.comForwardM,
                                         centre.y() + inward * shape.comInwardM, 0.0);
  f.comTarget.z() = 0.0;
  // Leaning over the support leg: its top toward the support side, i.e. a roll of −sign·lean.
  f.torsoRotation = kin::rotY(shape.torsoPitchRad) *
                    kin::rotX(-kin::sideSign(f.support) * shape.torsoLeanRad) *
                    torsoAtStand.linear();
  f.torsoHeightM = torsoAtStand.translation().z() - shape.hipDropM;
  f.kickPitchRadPerM = shape.kickPitchRadPerM;
  f.armSwingRadPerM = shape.armSwingRadPerM;
  f.upper = upperBodyOf(m, stand);
  const bool leftSupports = f.support == Side::Left;
  f.bothSoles = doubleSupportPolygon(m.sole, leftSupports ? f.supportSole : f.swingSoleAtStand,
                                     leftSupports ? f.swingSoleAtStand : f.supportSole);
  f.yawArmM = soleYawFrictionArmM(m.sole, config.supportYawFriction);
  return f;
}

/// The contour point that faces K in the orientation the legs actually give the swing sole at
/// t_k, with the sole placed by `offsetInRobot`; and that orientation.
struct ContactAtTk {
  FootContact contact;
  Eigen::Matrix3d soleRotationInRobot;
};

ContactAtTk contactAtTk(const KickFrame& f, const KickGeometryPlan& g,
                        const Eigen::Matrix3d& swingRotation, const Vector3d& offsetInRobot) {
  const kin::RobotModel& m = f.body.robot.model;
  Eigen::Vector2d xy = f.torsoAtStand.translation().head<2>();
  Isometry3d sole = Isometry3d::Identity();
  sole.linear() = swingRotation;
  sole.translation() = g.ballContactInRobotM - offsetInRobot;
  const Pose p = balancedPose(f, sole, xy, false);
  const Isometry3d actual = p.torso * kin::soleInTorso(m, f.swing, kin::legAngles(p.q, f.swing));
  return {solveFootContact(m.footFront.contour, f.swing, actual.linear(), g.kickDirectionInRobot,
                           f.config.contactHeightAboveSoleM),
          actual.linear()};
}

/// The verifying build keeps the trajectory of its third pass; while searching, two passes are
/// enough to rank shapes.
constexpr int kContactPasses = 3;
constexpr int kSearchContactPasses = 2;

/// Builds the kick with the contact offset solved in passes: the first from the flat-foot
/// solve, each later one from the orientation the legs gave the swing sole at t_k in the pass
/// before (the shared HipYawPitch costs it some yaw).
void buildWithContactPasses(const KickFrame& f, KickPlanResult& out, std::size_t stride, bool keep,
                            const Eigen::Matrix3d& swingRotation) {
  Vector3d offset = swingRotation * out.kick.geometry.footContact.contactInSoleM;
  for (int pass = 0; pass < kContactPasses; ++pass) {
    const bool last = pass == kContactPasses - 1;
    buildKick(f, out, stride, keep && last, offset);
    if (keep && last) break;  // the trajectory is built with this offset: keep them together
    if (out.reason == KickRefusal::Unreachable || out.reason == KickRefusal::TooLong) break;
    const ContactAtTk atTk = contactAtTk(f, out.kick.geometry, swingRotation, offset);
    if (!atTk.contact.ok()) break;
    out.kick.geometry.footContact = atTk.contact;
    offset = atTk.soleRotationInRobot * atTk.contact.contactInSoleM;
    if (!keep && pass == kSearchContactPasses - 1) break;
  }
}

/// The trajectory's poses become the commands, led for the servos; the plan is kept beside them.
void leadTheCommands(const KickBody& body, WholeBodyKick& kick) {
  model::JointTrajectory& t = *kick.trajectory;
  kick.plannedPoses.clear();
  for (std::size_t i = 0; i < t.size(); ++i) kick.plannedPoses.push_back(t[i]);
  const LedPoses led =
      leadForServos(kick.plannedPoses, body.robot.limits, body.speedFraction, body.servoLeadS);
  for (std::size_t i = 0; i < t.size(); ++i) t.setPose(i, led.commands[i]);
  kick.diagnostics.servoLeadS = body.servoLeadS;
  kick.diagnostics.leadSpeedCutTicks = led.speedCutTicks;
}

}  // namespace

KickPlanResult evaluateKick(const KickBody& body, const KickConfig& config,
                            const KickRequest& request, const KickShape& shape,
                            std::size_t stride) {
  KickPlanResult out;
  out.kick.shape = shape;
  const kin::RobotModel& m = body.robot.model;
  const Side swing = kickingLeg(request.ballInRobotM);
  const Eigen::Matrix3d swingRotation = swingSoleRotation(shape, swing);
  const KickGeometryResult geometry = geometryFor(m, config, request, shape, swingRotation);
  if (!geometry.ok()) {
    refuseBeforePoses(out, KickRefusal::Geometry,
                      fmt::format("{}: {}", reasonName(geometry.reason), geometry.message));
    return out;
  }
  out.kick.geometry = geometry.plan;
  out.kick.supportLeg = kin::otherSide(swing);
  if (auto inFoot = ballInFootMessage(m, config, request.ballInRobotM)) {
    refuseBeforePoses(out, KickRefusal::BallInFoot, std::move(*inFoot));
    return out;
  }

  const KickFrame f = kickFrame(body, config, swing, shape);
  const bool keep = stride == 1;
  if (keep) out.kick.trajectory = std::make_unique<model::JointTrajectory>();
  buildWithContactPasses(f, out, stride, keep, swingRotation);
  if (!out.ok()) out.kick.trajectory.reset();
  if (keep && out.ok()) leadTheCommands(body, out.kick);
  return out;
}

}  // namespace naokick::kick

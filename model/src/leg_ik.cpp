#include "naokick/model/leg_ik.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "naokick/model/rotation.hpp"

namespace naokick::model {
namespace {

/// Angles this close outside a limit are rounding, not a violation: clamped, still reachable.
constexpr double kLimitToleranceRad = 1e-9;
/// Below this hip-to-ankle distance (m) the direction of the leg is undefined.
constexpr double kTinyDistanceM = 1e-12;

/// The knee angle for a hip-to-ankle vector, with the vector shortened or lengthened to what
/// the knee limits allow. The knee bends one way only (the positive branch).
struct KneeSolution {
  Eigen::Vector3d hipToAnkle;  // possibly moved to the nearest reachable distance
  double kneeRad = 0.0;
  IkReason reason = IkReason::Reachable;
  double kneeExcessRad = 0.0;
  double requestedM = 0.0;
  double maxM = 0.0;
};

double hipToAnkleAtKnee(double l1, double l2, double kneeRad) {
  return std::sqrt(l1 * l1 + l2 * l2 + 2.0 * l1 * l2 * std::cos(kneeRad));
}

double kneeAtDistance(double l1, double l2, double d) {
  const double c = (d * d - l1 * l1 - l2 * l2) / (2.0 * l1 * l2);
  return std::acos(std::clamp(c, -1.0, 1.0));
}

KneeSolution solveKnee(const RobotModel& m, const model::JointLimit& knee,
                       Eigen::Vector3d hipToAnkle, const Eigen::Vector3d& straightDown) {
  const double l1 = m.thighLengthM;
  const double l2 = m.tibiaLengthM;
  KneeSolution k;
  k.requestedM = hipToAnkle.norm();
  k.maxM = knee.minRad <= 0.0 ? l1 + l2 : hipToAnkleAtKnee(l1, l2, knee.minRad);
  const double minM = hipToAnkleAtKnee(l1, l2, std::min(knee.maxRad, std::numbers::pi));
  double d = k.requestedM;
  if (d > k.maxM) {
    k.reason = IkReason::TooFar;
    d = k.maxM;
  } else if (d < minM) {
    k.reason = IkReason::JointLimit;
    k.kneeExcessRad = kneeAtDistance(l1, l2, d) - knee.maxRad;
    d = minM;
  }
  if (k.reason != IkReason::Reachable) {
    hipToAnkle = k.requestedM > kTinyDistanceM ? Eigen::Vector3d(hipToAnkle * (d / k.requestedM))
                                               : Eigen::Vector3d(straightDown * d);
  }
  k.hipToAnkle = hipToAnkle;
  k.kneeRad = std::clamp(kneeAtDistance(l1, l2, d), knee.minRad, knee.maxRad);
  return k;
}

bool isPose(const Eigen::Isometry3d& t) {
  if (!t.matrix().allFinite()) return false;
  const Eigen::Matrix3d r = t.linear();
  return (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-6 &&
         r.determinant() > 0.0;
}

/// Starts a result from the knee step.
LegIkResult fromKnee(const KneeSolution& k) {
  LegIkResult r;
  r.reason = k.reason;
  r.hipToAnkleM = k.requestedM;
  r.maxHipToAnkleM = k.maxM;
  if (k.reason == IkReason::JointLimit) {
    r.limitedJoint = LegJoint::KneePitch;
    r.limitExcessRad = k.kneeExcessRad;
  }
  r.anglesRad[index(LegJoint::KneePitch)] = k.kneeRad;
  return r;
}

/// Clamps every angle into its limits; a clamp beyond the tolerance makes the result
/// unreachable and names the joint that was furthest out.
void clampToLimits(LegIkResult& r, const model::JointLimits& limits, Side side) {
  for (std::size_t i = 0; i < kLegJointCount; ++i) {
    const auto j = static_cast<LegJoint>(i);
    const model::JointLimit& l = limits[lolaJoint(side, j)];
    double& q = r.anglesRad[i];
    const double excess = q < l.minRad ? l.minRad - q : (q > l.maxRad ? q - l.maxRad : 0.0);
    q = std::clamp(q, l.minRad, l.maxRad);
    if (excess > kLimitToleranceRad && excess > r.limitExcessRad) {
      r.limitedJoint = j;
      r.limitExcessRad = excess;
      if (r.reason == IkReason::Reachable) r.reason = IkReason::JointLimit;
    }
  }
  r.reachableFlag = r.reason == IkReason::Reachable;
}

void measureError(LegIkResult& r, const RobotModel& m, Side side, const Eigen::Isometry3d& target) {
  const Eigen::Isometry3d reached = soleInTorso(m, side, r.anglesRad);
  r.positionErrorM = (reached.translation() - target.translation()).norm();
  r.rotationErrorRad = rotationAngleBetweenRad(reached.linear(), target.linear());
}

LegIkResult invalidTarget(const model::JointLimits& limits, Side side) {
  LegIkResult r;
  r.reason = IkReason::InvalidTarget;
  clampToLimits(r, limits, side);  // zero pose, moved inside the limits if need be
  r.reachableFlag = false;
  return r;
}

}  // namespace

std::string_view reasonName(IkReason r) {
  switch (r) {
    case IkReason::Reachable:
      return "reachable";
    case IkReason::TooFar:
      return "too-far";
    case IkReason::JointLimit:
      return "joint-limit";
    case IkReason::InvalidTarget:
      return "invalid-target";
  }
  return "?";
}

LegIkResult solveLegIk(const RobotModel& m, const model::JointLimits& limits, Side side,
                       const Eigen::Isometry3d& soleInTorso) {
  if (!isPose(soleInTorso)) return invalidTarget(limits, side);
  const double s = sideSign(side);
  const double l1 = m.thighLengthM;
  const double l2 = m.tibiaLengthM;
  const Eigen::Matrix3d& soleR = soleInTorso.linear();
  const Eigen::Vector3d hip = m.hipInTorsoM(side);
  const Eigen::Vector3d ankle = soleInTorso.translation() + soleR.col(2) * m.footHeightM;

  const KneeSolution k =
      solveKnee(m, limits[lolaJoint(side, LegJoint::KneePitch)], ankle - hip, -soleR.col(2));
  LegIkResult r = fromKnee(k);
  const double knee = k.kneeRad;

  // The hip seen from the foot depends on the knee, ankle pitch and ankle roll only:
  // Rx(ar)·hipInFoot lies in the foot's xz-plane.
  // Of the two roll solutions (θ, θ + π) take the one in [−π/2, π/2]: in a deep crouch the hip
  // can be below the foot's plane (z < 0), and then it is the one with the negative height.
  const Eigen::Vector3d hipInFoot = soleR.transpose() * (-k.hipToAnkle);
  const double up = hipInFoot.z() >= 0.0 ? 1.0 : -1.0;
  const double ankleRoll = std::atan2(up * hipInFoot.y(), up * hipInFoot.z());
  const double hipAboveAnkle = up * std::hypot(hipInFoot.y(), hipInFoot.z());
  const double anklePitch = std::atan2(-l1 * std::sin(knee), l1 * std::cos(knee) + l2) -
                            std::atan2(hipInFoot.x(), hipAboveAnkle);

  // The thigh's orientation = R_hyp(a)·Rx(hr)·Ry(hp). With the yaw-pitch axis u = Rx(σπ/4)·(∓z)
  // this is Rx(σπ/4)·Rz(−σ·hyp)·Rx(hr − σπ/4)·Ry(hp): a z-x-y Euler decomposition.
  const Eigen::Matrix3d thigh =
      soleR * rotX(ankleRoll).transpose() * rotY(knee + anklePitch).transpose();
  const Eigen::Matrix3d n = rotX(-s * std::numbers::pi / 4.0) * thigh;
  const double ex = std::atan2(n(2, 1), std::hypot(n(0, 1), n(1, 1)));
  const double ez = std::atan2(-n(0, 1), n(1, 1));
  const double ey = std::atan2(-n(2, 0), n(2, 2));

  r.anglesRad[index(LegJoint::HipYawPitch)] = -s * ez;
  r.anglesRad[index(LegJoint::HipRoll)] = ex + s * std::numbers::pi / 4.0;
  r.anglesRad[index(LegJoint::HipPitch)] = ey;
  r.anglesRad[index(LegJoint::AnklePitch)] = anklePitch;
  r.anglesRad[index(LegJoint::AnkleRoll)] = ankleRoll;
  clampToLimits(r, limits, side);
  if (!r.reachable()) measureError(r, m, side, soleInTorso);
  return r;
}

LegIkResult solveLegIkWithHipYawPitch(const RobotModel& m, const model::JointLimits& limits,
                                      Side side, const Eigen::Isometry3d& soleInTorso,
                                      double hipYawPitchRad) {
  if (!isPose(soleInTorso) || !std::isfinite(hipYawPitchRad)) return invalidTarget(limits, side);
  const double l1 = m.thighLengthM;
  const double l2 = m.tibiaLengthM;
  // Work in the pelvis frame (at the hip, after the given HipYawPitch rotation).
  const Eigen::Matrix3d pelvis =
      Eigen::AngleAxisd(hipYawPitchRad, m.hipYawPitchAxisOf(side)).toRotationMatrix();
  const Eigen::Matrix3d soleR = pelvis.transpose() * soleInTorso.linear();
  const Eigen::Vector3d sole =
      pelvis.transpose() * (soleInTorso.translation() - m.hipInTorsoM(side));
  const Eigen::Vector3d ankle = sole + soleR.col(2) * m.footHeightM;

  const KneeSolution k =
      solveKnee(m, limits[lolaJoint(side, LegJoint::KneePitch)], ankle, -Eigen::Vector3d::UnitZ());
  LegIkResult r = fromKnee(k);
  const double knee = k.kneeRad;
  const Eigen::Vector3d& a = k.hipToAnkle;

  // ankle = Rx(hr)·Ry(hp)·[(0,0,−l1) + Ry(knee)·(0,0,−l2)]
  // Roll in [−π/2, π/2]: normally the ankle is below the hip (z < 0); if not, the other branch.
  const double down = a.z() <= 0.0 ? 1.0 : -1.0;
  const double hipRoll = std::atan2(down * a.y(), -down * a.z());
  const double ankleBelowHip = down * std::hypot(a.y(), a.z());
  const double hipPitch =
      std::atan2(-l2 * std::sin(knee), l1 + l2 * std::cos(knee)) - std::atan2(a.x(), ankleBelowHip);
  // The foot's remaining rotation Ry(ap)·Rx(ar)·Rz(yaw error): meet the sole normal exactly.
  const Eigen::Matrix3d q = (rotX(hipRoll) * rotY(hipPitch + knee)).transpose() * soleR;
  const double anklePitch = std::atan2(q(0, 2), q(2, 2));
  const double ankleRoll = std::atan2(-q(1, 2), std::hypot(q(0, 2), q(2, 2)));
  r.soleYawErrorRad = std::atan2(q(1, 0), q(1, 1));

  r.anglesRad[index(LegJoint::HipYawPitch)] = hipYawPitchRad;
  r.anglesRad[index(LegJoint::HipRoll)] = hipRoll;
  r.anglesRad[index(LegJoint::HipPitch)] = hipPitch;
  r.anglesRad[index(LegJoint::AnklePitch)] = anklePitch;
  r.anglesRad[index(LegJoint::AnkleRoll)] = ankleRoll;
  clampToLimits(r, limits, side);
  if (r.reachable()) {
    r.rotationErrorRad = std::abs(r.soleYawErrorRad);
  } else {
    measureError(r, m, side, soleInTorso);
  }
  return r;
}

void LegsIkResult::writeTo(JointAngles& q) const {
  setLegAngles(q, otherSide(support), otherLeg.anglesRad);
  setLegAngles(q, support, supportLeg.anglesRad);  // its HipYawPitch wins (they are equal anyway)
}

LegsIkResult solveLegsIk(const RobotModel& m, const model::JointLimits& limits,
                         const Eigen::Isometry3d& leftSoleInTorso,
                         const Eigen::Isometry3d& rightSoleInTorso, Side support) {
  LegsIkResult r{
      support,
      solveLegIk(m, limits, support, support == Side::Left ? leftSoleInTorso : rightSoleInTorso),
      {}};
  const Side other = otherSide(support);
  r.otherLeg = solveLegIkWithHipYawPitch(m, limits, other,
                                         other == Side::Left ? leftSoleInTorso : rightSoleInTorso,
                                         r.supportLeg.anglesRad[index(LegJoint::HipYawPitch)]);
  return r;
}

std::string describe(const LegIkResult& r, Side side) {
  static constexpr std::array<std::string_view, kLegJointCount> kLegJointNames = {
      "HipYawPitch", "HipRoll", "HipPitch", "KneePitch", "AnklePitch", "AnkleRoll"};
  const std::string leg = side == Side::Left ? "left" : "right";
  std::string limited;
  if (r.limitedJoint) {
    const std::size_t j = index(*r.limitedJoint);
    limited = fmt::format("{} ({}) would be {:.4f} rad past its limit", kLegJointNames[j],
                          lola::name(lolaJoint(side, *r.limitedJoint)), r.limitExcessRad);
  }
  switch (r.reason) {
    case IkReason::Reachable:
      if (r.soleYawErrorRad != 0.0) {
        return fmt::format("{} leg: reachable; sole yaw off by {:.6f} rad (shared HipYawPitch)",
                           leg, r.soleYawErrorRad);
      }
      return fmt::format("{} leg: reachable", leg);
    case IkReason::TooFar:
      return fmt::format(
          "{} leg: too far: the ankle is {:.4f} m from the hip, the leg reaches {:.4f} m{}{}; "
          "nearest pose misses by {:.4f} m, {:.4f} rad",
          leg, r.hipToAnkleM, r.maxHipToAnkleM, limited.empty() ? "" : ", and ", limited,
          r.positionErrorM, r.rotationErrorRad);
    case IkReason::JointLimit:
      return fmt::format(
          "{} leg: outside a joint limit: {}; nearest pose misses by {:.4f} m, {:.4f} rad", leg,
          limited, r.positionErrorM, r.rotationErrorRad);
    case IkReason::InvalidTarget:
      return fmt::format("{} leg: invalid target (not finite or not a rotation)", leg);
  }
  return leg + ": ?";
}

}  // namespace naokick::model

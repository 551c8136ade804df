#pragma once
// Analytic (closed-form, no iteration) inverse kinematics of the NAO's legs. Targets are sole
// poses in the torso frame. Results are values: angles that are always inside the joint limits
// and never NaN, a reachable flag, and the reason when not reachable (then the angles are the
// nearest reachable solution: the leg stretched toward the target, joints clamped).

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <string_view>

#include "naokick/model/forward_kinematics.hpp"
#include "naokick/model/joint_limits.hpp"
#include "naokick/model/robot_model.hpp"

namespace naokick::model {

enum class IkReason {
  Reachable,      // met exactly, inside all limits
  TooFar,         // the ankle is farther from the hip than the stretched leg reaches
  JointLimit,     // a joint would have to go past its limit (see LegIkResult::limitedJoint)
  InvalidTarget,  // NaN/inf or a matrix that is not a rotation
};

/// "reachable", "too-far", "joint-limit", "invalid-target". Real-time safe.
std::string_view reasonName(IkReason r);

struct [[nodiscard]] LegIkResult {
  LegAngles anglesRad{};  // always inside the limits, never NaN
  bool reachableFlag = false;
  IkReason reason = IkReason::InvalidTarget;
  /// The joint that was clamped hardest (set for JointLimit; may also be set with TooFar).
  std::optional<LegJoint> limitedJoint;
  double limitExcessRad = 0.0;  // how far past its limit that joint would have had to go
  double hipToAnkleM = 0.0;     // the requested hip-to-ankle distance
  double maxHipToAnkleM = 0.0;  // the leg's reach inside the knee limits
  /// Distance and angle between the reached and the requested sole pose (0 when reachable;
  /// for a coupled leg the rotation error is the yaw below).
  double positionErrorM = 0.0;
  double rotationErrorRad = 0.0;
  /// Coupled leg only: the requested sole = reached sole · Rz(soleYawErrorRad) (about the
  /// sole's own z axis). 0 for a leg solved with its own HipYawPitch.
  double soleYawErrorRad = 0.0;

  [[nodiscard]] bool reachable() const { return reachableFlag; }
};

/// One leg with its own HipYawPitch: exact for any reachable 6-DoF sole pose.
/// Real-time safe: closed form, fixed-size types, no allocation.
[[nodiscard]] LegIkResult solveLegIk(const RobotModel& model, const model::JointLimits& limits,
                                     Side side, const Eigen::Isometry3d& soleInTorso);

/// One leg whose HipYawPitch is given (the shared motor set by the other leg): the sole
/// position and the sole's normal are met exactly when reachable; the yaw about the sole's
/// normal cannot be and is reported as soleYawErrorRad (a yaw error alone keeps reachable =
/// true). Real-time safe.
[[nodiscard]] LegIkResult solveLegIkWithHipYawPitch(const RobotModel& model,
                                                    const model::JointLimits& limits, Side side,
                                                    const Eigen::Isometry3d& soleInTorso,
                                                    double hipYawPitchRad);

struct [[nodiscard]] LegsIkResult {
  Side support = Side::Left;
  LegIkResult supportLeg;  // met exactly when reachable
  LegIkResult otherLeg;    // with the support leg's HipYawPitch; see its soleYawErrorRad
  [[nodiscard]] bool reachable() const { return supportLeg.reachable() && otherLeg.reachable(); }
  /// Both legs' angles as one leg per side. Real-time safe.
  const LegIkResult& leg(Side s) const { return s == support ? supportLeg : otherLeg; }
  /// The 11 leg joints written into `q` (others untouched). Real-time safe.
  void writeTo(JointAngles& q) const;
};

/// Both legs with the one shared HipYawPitch motor: the support foot is met exactly, the other
/// leg takes the support leg's HipYawPitch and absorbs the yaw difference. Real-time safe.
[[nodiscard]] LegsIkResult solveLegsIk(const RobotModel& model, const model::JointLimits& limits,
                                       const Eigen::Isometry3d& leftSoleInTorso,
                                       const Eigen::Isometry3d& rightSoleInTorso, Side support);

/// A sentence for people, e.g. "too far: the ankle is 0.2300 m from the hip, the leg reaches
/// 0.2029 m". Not real-time safe (allocates).
std::string describe(const LegIkResult& r, Side side);

}  // namespace naokick::model

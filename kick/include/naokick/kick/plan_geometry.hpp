#pragma once
// The naive geometric plan of one kick (the paper's KMGS, §III): θ and the leg, the contact
// point on the ball, the contact point on the foot, the three via points and the two cubic
// segments. No whole-body motion and no IK: the feasibility search sits on top of this.
// Not real-time safe (a failure's text allocates); it runs once per kick.

#include <Eigen/Core>
#include <string>
#include <string_view>

#include "naokick/kick/cubic_segments.hpp"
#include "naokick/kick/foot_contact.hpp"
#include "naokick/kick/kick_config.hpp"
#include "naokick/kick/kick_geometry.hpp"
#include "naokick/kick/kick_request.hpp"

namespace naokick::kick {

struct KickGeometryPlan {
  Side kickingLeg = Side::Right;
  double thetaRad = 0.0;
  Eigen::Vector3d kickDirectionInRobot = Eigen::Vector3d::UnitX();  // K
  Eigen::Vector3d ballContactInRobotM = Eigen::Vector3d::Zero();    // p_Bc
  /// The contact on the kicking foot (sole frame of that foot), solved with the swing sole's
  /// orientation from the free parameters.
  FootContact footContact;
  Eigen::Matrix3d swingSoleRotationInRobot = Eigen::Matrix3d::Identity();
  /// Where that contour point is while the foot stands flat at its stand place (Fig. 5).
  Eigen::Vector3d footContactAtStandInRobotM = Eigen::Vector3d::Zero();
  Eigen::Vector3d startInRobotM = Eigen::Vector3d::Zero();    // p_Rc,0
  Eigen::Vector3d contactInRobotM = Eigen::Vector3d::Zero();  // p_Rc,k = p_Bc
  Eigen::Vector3d endInRobotM = Eigen::Vector3d::Zero();      // p_Rc,f
  CubicSegments segments;
  double contactSpeedMps = 0.0;  // |q1′(t_k)|
};

enum class PlanReason {
  Ok,
  InvalidInput,        // not finite
  TargetAtBall,        // the target is (almost) where the ball is: no direction
  ContactUnreachable,  // no point of the foot's contour faces along K (see the message)
  BadSegments,         // the cubic system cannot be solved (timing)
};
std::string_view reasonName(PlanReason r);

struct [[nodiscard]] KickGeometryResult {
  KickGeometryPlan plan;  // zero-valued (never NaN) when not ok
  PlanReason reason = PlanReason::InvalidInput;
  std::string message;
  [[nodiscard]] bool ok() const { return reason == PlanReason::Ok; }
};

/// The naive plan for kicking the ball at `ballInRobot` toward `targetInRobot` (both {R}), with
/// the foot whose front is `footFront` (the robot's, model::RobotModel::footFront.contour).
[[nodiscard]] KickGeometryResult planKickGeometry(const FootContour& footFront,
                                                  const KickConfig& config,
                                                  const Eigen::Vector3d& ballInRobot,
                                                  const Eigen::Vector3d& targetInRobot,
                                                  const KickFreeParameters& free);

[[nodiscard]] KickGeometryResult planKickGeometry(const FootContour& footFront,
                                                  const KickConfig& config,
                                                  const KickRequest& request,
                                                  const KickFreeParameters& free);

/// With the target on the goal by the paper's rule: the leg from the ball's side, the target on
/// the goal's opposite side, inset by config.goalTargetInsetFraction.
[[nodiscard]] KickGeometryResult planKickAtGoal(const FootContour& footFront,
                                                const KickConfig& config,
                                                const Eigen::Vector3d& ballInRobot,
                                                const GoalPostsInRobot& goal,
                                                const KickFreeParameters& free);

/// The swing sole's origin in {R} at kick time t: the contact point's path minus the contact
/// point's offset in the sole frame, R_sole·ˢp_c (the sole keeps its orientation). Real-time
/// safe.
Eigen::Vector3d swingSoleOriginAt(const KickGeometryPlan& plan, double tS);

}  // namespace naokick::kick

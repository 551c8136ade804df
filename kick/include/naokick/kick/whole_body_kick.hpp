#pragma once
// The whole kick as the robot performs it: incline (CoM over the support sole, both feet down),
// traction (swing foot to p_Rc,0), kick (the two cubics through p_Bc), wrap-up (swing foot back
// down beside the support foot), return (CoM back to the middle) — every pose from the model,
// none recorded. The result is a joint trajectory, one pose per 12 ms, planned once per kick
// (not in the tick) and played by the motion module's tick: the plan's poses commanded ahead
// for the servos' lag (servo_lead.hpp), the poses themselves kept beside it.
//
// World frame: {R} of the standing robot, which stays put while the support sole stands still.
// During single support the torso is placed, every tick, so that the whole-body CoM sits on a
// chosen point of the support sole (static balance, the model's own CoM, arms included).

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "naokick/kick/kick_body.hpp"
#include "naokick/kick/kick_config.hpp"
#include "naokick/kick/kick_request.hpp"
#include "naokick/kick/plan_geometry.hpp"
#include "naokick/model/joint_trajectory.hpp"

namespace naokick::kick {

/// What the paper leaves free and the plan chooses per kick (kick-feasibility.md).
struct KickShape {
  double comForwardM = 0.0;    // CoM target ahead of the support sole's outline centre
  double comInwardM = 0.0;     // … and toward the swing foot
  double torsoLeanRad = 0.0;   // torso roll over the support leg
  double torsoPitchRad = 0.0;  // torso pitch (forward positive)
  double hipDropM = 0.0;       // torso lowered from the stand height in single support
  double swingRollRad = 0.0;   // swing sole roll about its x, positive lifts its inner edge
  double swingPitchRad = 0.0;  // swing sole pitch, positive toe down
  /// In the kick phase the swing sole pitches toe-down by this much per metre it is behind p_Bc
  /// along K (toe-up past it): the foot swings like the leg instead of keeping its orientation,
  /// so the hip and the knee drive the contact point and the ankle need not undo them. 0 at
  /// contact, where the contour's normal is along K.
  double kickPitchRadPerM = 0.0;
  /// The arms counter-swing in the kick phase, by this much ShoulderPitch per metre the contact
  /// point has come along K (the swing side's arm back, the other forward), and return in
  /// wrap-up: their momentum takes some of the swing leg's yaw moment off the support foot.
  double armSwingRadPerM = 0.0;
  Eigen::Vector2d startOffsetAlongKUpM{-0.05, 0.02};  // p_Rc,0 − p_Bc: (along K, up)
  Eigen::Vector2d endOffsetAlongKUpM{0.04, 0.01};     // p_Rc,f − p_Bc
};

/// The shape the config's defaults give: CoM over the sole centre, torso upright, foot flat.
KickShape defaultShape(const KickConfig& config);

enum class Phase : std::uint8_t { Incline, Traction, Kick, WrapUp, Return };
inline constexpr std::size_t kPhaseCount = 5;
std::string_view phaseName(Phase p);

enum class KickRefusal : std::uint8_t {
  None,
  Geometry,       // θ, the contact on the foot or the cubics failed (see the message)
  Unreachable,    // a pose the legs cannot take inside the joint limits
  ComMargin,      // the CoM comes closer than margins.com_margin_m to the support sole's edge
  FootCollision,  // the sole outlines come closer than margins.foot_clearance_m
  GroundContact,  // the swing sole would dip into the ground
  JointSpeed,     // a joint would have to move faster than safety.speed_fraction × its speed
  ContactMiss,    // the contact point or its normal misses p_Bc / K (model mismatch)
  TooLong,        // more ticks than a JointTrajectory holds
  BallInFoot,     // the ball lies inside a standing foot's outline (ball_clearance.hpp)
  ZmpMargin,      // the whole-body ZMP comes closer than balance.zmp_margin_m to the sole's edge
  SupportYaw,     // the swing's yaw moment would need more friction than the support sole has
  PassTooLong,    // a pass (KickRequest::passDistanceM) needs a faster swing than the fastest kick
  MotorTorque,    // a swing-leg joint needs more torque than its motor gives at that speed
};
std::string_view refusalName(KickRefusal r);

/// The figures a kick is judged by, over every tick (or every `stride`-th while searching).
struct KickDiagnostics {
  double minComMarginM = 0.0;        // single support: CoM ground point to the support sole edge
  double minSoleGapM = 0.0;          // the two outlines seen from above
  double minGroundClearanceM = 0.0;  // swing sole's lowest corner above the ground, mid-swing
  std::size_t lowestSwingTick = 0;   // … at this trajectory index
  /// The same during the kick phase only, where the foot sweeps fast and low toward the ball.
  double minKickGroundClearanceM = 0.0;
  /// Dynamic balance in single support (zmp.hpp): the ZMP to the support sole's edge and when
  /// it came closest; the largest vertical moment on the support foot, and per newton of load.
  double minZmpMarginM = 0.0;
  double zmpWorstTimeS = 0.0;
  double maxYawMomentNm = 0.0;
  double maxYawArmM = 0.0;
  /// The swing leg's motors in the air (swing_torque.hpp): the largest share of its motor's
  /// torque at its speed that a joint needs, which joint, when, and its torque and speed there.
  double maxMotorLoad = 0.0;
  lola::Joint motorLoadJoint = lola::Joint::RHipPitch;
  double motorLoadTimeS = 0.0;
  double motorLoadTorqueNm = 0.0;
  double motorLoadSpeedRadPerS = 0.0;
  double minJointSlackRad = 0.0;  // leg joints to their limits
  lola::Joint tightestJoint = lola::Joint::LHipYawPitch;
  double maxSpeedRatio = 0.0;  // |Δq| / (speed_fraction · speed · 12 ms), ≤ 1 to pass
  lola::Joint fastestJoint = lola::Joint::LHipYawPitch;
  double contactErrorM = 0.0;          // FK of the commanded joints at t_k: contact point to p_Bc
  double contactNormalErrorRad = 0.0;  // the contour's normal there to K
  double swingYawErrorRad = 0.0;       // the shared HipYawPitch's cost at contact
  double swingYawDriftRad = 0.0;       // how far it turns from the kick phase's start to contact
  double contactSpeedMps = 0.0;
  /// The commands' lead over the plan (KickBody::servoLeadS) and the ticks where a joint's
  /// speed limit cut it.
  double servoLeadS = 0.0;
  std::size_t leadSpeedCutTicks = 0;
  /// What the ball model (KickConfig::ball) expects of this contact speed.
  double expectedBallSpeedMps = 0.0;
  double expectedDistanceM = 0.0;
  std::size_t contactTick = 0;                        // trajectory index at t_k
  std::array<std::size_t, kPhaseCount> phaseStart{};  // trajectory index where each Phase begins
  std::size_t ticks = 0;
  /// Unreachable poses: how far the worst one misses (m, plus 5 cm per rad past a limit); 0 when
  /// every pose is reachable.
  double worstMissM = 0.0;
  double score = 0.0;  // the smallest margin, normalised (m); ≥ 0 passes
  /// What the shape search climbs: a soft minimum of the same margins (τ = 1 mm, ≤ score). The
  /// margins that do not bind still pull, so the search does not stop anywhere on a plateau of
  /// equal smallest margins, and its result moves with the request instead of jumping.
  double searchScore = 0.0;
};

struct WholeBodyKick {
  KickGeometryPlan geometry;
  KickShape shape;
  KickDiagnostics diagnostics;
  Side supportLeg = Side::Left;
  /// What the tick commands: the plan led for the servos (servo_lead.hpp); null when refused.
  std::unique_ptr<model::JointTrajectory> trajectory;
  /// The planned poses themselves, one per tick: where the body should be (every figure in the
  /// diagnostics is of these).
  std::vector<model::JointAngles> plannedPoses;
  /// Per tick, the swing foot's contact point by FK of the commanded joints ({R}), for plots.
  std::vector<Eigen::Vector3d> contactPointPathInRobot;
};

struct [[nodiscard]] KickPlanResult {
  WholeBodyKick kick;
  KickRefusal reason = KickRefusal::Geometry;
  std::string message;
  /// Where the robot would have to step, in {R}, for the kick to fit (zero if not known).
  Eigen::Vector2d suggestedOffsetM = Eigen::Vector2d::Zero();
  bool offsetFound = false;
  [[nodiscard]] bool ok() const { return reason == KickRefusal::None; }
};

/// One whole-body kick with the given shape, checked at every `stride`-th tick (1 = every tick,
/// the only setting that may be executed). Not real-time safe (allocates; ~1–3 ms).
[[nodiscard]] KickPlanResult evaluateKick(const KickBody& body, const KickConfig& config,
                                          const KickRequest& request, const KickShape& shape,
                                          std::size_t stride = 1);

/// The kick planned online: searches the shape (from the warm-start table's blend, a few small
/// pattern-search steps if it misses, the cold pattern search from two starts if that misses too;
/// maximising a soft minimum of the margins, on the right-leg twin of the request so that mirrored
/// requests get the same shape), then verifies it at every tick on the request itself. A refused
/// kick says why, and where the robot would have to step for it to fit. The fastest kick the
/// requirements hold: refused at kick.yaml's t_k, it is planned again at each of
/// kick_path.slower_phases_s; a pass (KickRequest::passDistanceM) faster than the fastest kick is
/// refused. Not real-time safe (≈ 4 ms from the table in a release build, ≈ 0.3 s cold;
/// kick_search.hpp, docs/kick.md).
[[nodiscard]] KickPlanResult planKick(const KickBody& body, const KickConfig& config,
                                      const KickRequest& request);

}  // namespace naokick::kick

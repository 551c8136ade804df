#pragma once
// The walk planned whole before it starts, as the kick is: footsteps from the request, a ZMP
// reference on the support soles, the CoM from it by preview control, the swing sole lifted on
// a fixed profile, and every tick's legs from the analytic IK with the torso placed so that the
// model's whole-body CoM is where the preview wants it. The result is one joint trajectory that
// starts and ends on the stand, played by the tick like a kick, and the planned odometry.
// A walk under way is changed by planning its continuation from one of its step boundaries
// (planWalkOn): the new trajectory starts on that tick's pose and CoM state, and the tick
// switches to it there (motion::Requests::continuation).

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "naokick/model/joint_trajectory.hpp"
#include "naokick/model/robot.hpp"
#include "naokick/walk/footsteps.hpp"
#include "naokick/walk/walk_config.hpp"

namespace naokick::walk {

/// What the walk needs of the robot: the body, the stand it starts and ends on, the speed.
struct WalkBody {
  const model::Robot& robot;
  model::JointAngles standRad;
  double speedFraction = 0.0;  // of each joint's no-load speed, per tick at most
};

struct WalkDiagnostics {
  std::size_t ticks = 0;
  double durationS = 0.0;
  double maxSpeedRatio = 0.0;  // of the allowed joint step, over the walk
  lola::Joint fastestJoint = lola::Joint::HeadYaw;
  double maxZmpErrorM = 0.0;        // the preview's ZMP against its reference
  double minZmpMarginM = INFINITY;  // the planned ZMP inside the support sole, on one foot
  double maxComErrorM = 0.0;        // the model's CoM against the preview's
  double maxSoleYawErrorRad = 0.0;  // what the shared HipYawPitch leaves of a sole's yaw
};

/// A tick a walk can be carried on from: the last tick before a step's double support.
struct WalkBoundary {
  std::size_t tick = 0;                            // in the plan's trajectory
  StepState steps;                                 // the feet, W, the step before and its velocity
  Eigen::Vector3d comX = Eigen::Vector3d::Zero();  // the preview's CoM: position, velocity,
  Eigen::Vector3d comY = Eigen::Vector3d::Zero();  // acceleration, in the start frame
  model::JointAngles q{};                          // the pose at `tick`
  model::Support support = model::Support::Both;
};

struct WalkPlan {
  bool accepted = false;
  std::string message;        // why not, when refused
  bool speedRefused = false;  // refused because a joint would move too fast
  WalkRequest request;
  FootstepPlan footsteps;
  std::unique_ptr<model::JointTrajectory> trajectory;  // set when accepted
  WalkDiagnostics diagnostics;
  std::vector<WalkBoundary> boundaries;  // one before each step, in the order of the ticks
  /// The planned odometry: where the walk leaves the robot's frame, in its start frame.
  [[nodiscard]] GroundPose odometry() const { return footsteps.end; }
};

/// Plans `request` (a walk-to with smaller steps where a joint would be too fast at the
/// limits); refused (with the reason named) when the request is past the limits, a
/// pose is out of the legs' reach, a joint would move faster than allowed or the walk does not
/// fit in a trajectory. Not real-time safe (allocates; a few ms a second walked).
[[nodiscard]] WalkPlan planWalk(const WalkBody& body, const WalkConfig& config,
                                const WalkRequest& request);

/// The walk carried on from `from` (a boundary of a plan of the same body and config) at the
/// velocity of `request` for its `forS`, then stopped on the stand, refused as planWalk refuses
/// (and a walk-to, which does not continue a walk). Its trajectory's first pose is `from.q`;
/// its odometry and boundaries are in the first walk's start frame. Not real-time safe.
[[nodiscard]] WalkPlan planWalkOn(const WalkBody& body, const WalkConfig& config,
                                  const WalkBoundary& from, const WalkRequest& request);

/// The plan for people and tools: request, steps, odometry, diagnostics.
[[nodiscard]] nlohmann::json walkSummary(const WalkPlan& plan);

}  // namespace naokick::walk

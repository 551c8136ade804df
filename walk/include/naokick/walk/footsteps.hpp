#pragma once
// Where the feet go: from a requested velocity (vx, vy, ω) held for a time, the footsteps of a
// walk that starts from the stand, ramps up and down inside the acceleration limits, and stops
// with the feet side by side again. The walk's frame W moves by (vx T, …) a step; each swing
// sole lands where the stand puts that foot in the new W. Sideways and turning motion is taken
// only by the foot on the side it goes (twice as much), so that the feet never cross; the other
// foot closes up on its step.

#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "naokick/model/side.hpp"
#include "naokick/walk/walk_config.hpp"

namespace naokick::walk {

/// A pose on the ground: x, y (m) and yaw (rad) in the walk's start frame ({R} at the stand).
struct GroundPose {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
  /// This pose followed by `d`, given in this pose's own frame.
  [[nodiscard]] GroundPose then(const GroundPose& d) const;
  /// `p`, given in this pose's frame, in the start frame.
  [[nodiscard]] Eigen::Vector2d apply(const Eigen::Vector2d& p) const;
  /// The same pose in 3D, on the ground (z = 0).
  [[nodiscard]] Eigen::Isometry3d isometry() const;
};

/// The velocity asked for, in the robot's own frame (x forward, y left, ω counter-clockwise),
/// held for `forS` seconds (the ramps up and down included); or, with `to`, the pose in the
/// start frame to walk to, as fast as the limits allow (the velocity and `forS` unused).
struct WalkRequest {
  double vxMps = 0.0;
  double vyMps = 0.0;
  double omegaRadPerS = 0.0;
  double forS = 0.0;
  std::optional<GroundPose> to;
  double toSpeedShare = 1.0;  // a walk-to's steps at this share of the limits' ellipse
};

/// A walk at (vx, vy, ω) for `forS`.
[[nodiscard]] inline WalkRequest velocityRequest(double vxMps, double vyMps, double omegaRadPerS,
                                                 double forS) {
  WalkRequest r;
  r.vxMps = vxMps;
  r.vyMps = vyMps;
  r.omegaRadPerS = omegaRadPerS;
  r.forS = forS;
  return r;
}

/// A walk to `to` (in the start frame).
[[nodiscard]] inline WalkRequest walkToRequest(const GroundPose& to) {
  WalkRequest r;
  r.to = to;
  return r;
}

/// A walk from the command line: `to` ("x,y,θ", θ in degrees) when it is not empty, else
/// `velocity` ("vx,vy,ω") for `forS`. `velocityOption` and `toOption` name the options in the
/// error, a config::NumberListError (std::invalid_argument). Not real-time safe.
[[nodiscard]] WalkRequest parseWalkRequest(const std::string& velocity, double forS,
                                           const std::string& to, std::string_view velocityOption,
                                           std::string_view toOption);

struct Footstep {
  model::Side swing = model::Side::Left;
  GroundPose from;     // the swing sole before the step
  GroundPose to;       // … and where it lands
  GroundPose support;  // the support sole, which stays
  GroundPose frame;    // the walk's frame W after the step
  /// The walk's velocity over the step (vx, vy, ω); zero on the closing steps.
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
};

struct FootstepPlan {
  std::vector<Footstep> steps;
  GroundPose end;  // the walk's frame after the last step: where the stand is again
  [[nodiscard]] bool empty() const { return steps.empty(); }
};

/// Why a request cannot be walked (speeds past walk.yaml's limits, together past their
/// ellipse, a duration out of range, a number not finite), naming the key; "" when it can.
[[nodiscard]] std::string requestRefusal(const WalkRequest& request, const WalkConfig& config);

/// The farthest a walk-to may go, and the most steps it may take to get there.
inline constexpr double kLongestWalkToM = 3.0;

/// The footsteps of `request`, which must pass requestRefusal. `standSoles` are the soles at
/// the stand (left, right) in the start frame. Not real-time safe (allocates).
[[nodiscard]] FootstepPlan planFootsteps(const WalkRequest& request, const WalkConfig& config,
                                         const std::array<GroundPose, 2>& standSoles);

/// A walk under way, between two steps: where the feet and W are, the foot that stepped last
/// and the velocity of its step.
struct StepState {
  std::array<GroundPose, 2> feet;  // left, right, in the start frame
  GroundPose frame;                // W
  model::Side lastSwing = model::Side::Left;
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // vx, vy, ω
};

/// The footsteps that carry a walk on from `from` at the velocity of `request` (which must pass
/// requestRefusal; a walk-to is not continued): the velocity changed from `from.velocity` to
/// the new one inside the acceleration limits, held, ramped down and closed up as a walk from
/// the stand is, `request.forS` after `from`. The feet alternate on from the last swing. Not
/// real-time safe (allocates).
[[nodiscard]] FootstepPlan continueFootsteps(const WalkRequest& request, const WalkConfig& config,
                                             const std::array<GroundPose, 2>& standSoles,
                                             const StepState& from);

}  // namespace naokick::walk

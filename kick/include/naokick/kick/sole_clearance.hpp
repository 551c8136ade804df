#pragma once
// Distances that keep the swing foot clear: between the two sole outlines seen from above, and
// of the swing sole above the ground. Real-time safe (fixed-size types).

#include <Eigen/Geometry>
#include <array>

#include "naokick/model/robot_model.hpp"

namespace naokick::kick {

using model::Side;
using model::SoleOutline;

/// The distance from p to the segment a–b (seen from above). Real-time safe.
double pointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                            const Eigen::Vector2d& b);

/// The four corners of a sole outline in the world frame (the sole's pose in it).
std::array<Eigen::Vector3d, 4> soleCorners(const SoleOutline& sole, Side side,
                                           const Eigen::Isometry3d& soleInWorld);

/// The gap (m) between the ground projections of two sole outlines: positive when apart,
/// 0 when touching or overlapping (then −1e-3 per mm of overlap is not measured: overlap is 0).
double soleGapM(const SoleOutline& sole, Side sideA, const Eigen::Isometry3d& soleAInWorld,
                Side sideB, const Eigen::Isometry3d& soleBInWorld);

/// The lowest corner of a sole outline above the ground (z = 0), m; negative below it.
double soleHeightAboveGroundM(const SoleOutline& sole, Side side,
                              const Eigen::Isometry3d& soleInWorld);

}  // namespace naokick::kick

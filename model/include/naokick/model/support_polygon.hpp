#pragma once
// Is a ground point (the CoM's projection) inside a sole's outline? Real-time safe.

#include <Eigen/Core>

#include "naokick/model/robot_model.hpp"

namespace naokick::model {

/// Signed distance (m) from a point in the sole frame (x, y) to the nearest edge of that side's
/// sole rectangle: positive inside, negative outside (then the largest edge overshoot,
/// negated). Real-time safe.
double soleEdgeMarginM(const SoleOutline& sole, Side side, const Eigen::Vector2d& pointInSoleM);

/// True if the point lies inside the sole rectangle with at least `marginM` to every edge.
/// Real-time safe.
bool isInsideSole(const SoleOutline& sole, Side side, const Eigen::Vector2d& pointInSoleM,
                  double marginM);

}  // namespace naokick::model

#include "naokick/model/support_polygon.hpp"

#include <algorithm>

namespace naokick::model {

double soleEdgeMarginM(const SoleOutline& sole, Side side, const Eigen::Vector2d& p) {
  // In the sole frame the left foot's outer edge is at +y, the right foot's at −y.
  const double yMin = side == Side::Left ? -sole.innerM : -sole.outerM;
  const double yMax = side == Side::Left ? sole.outerM : sole.innerM;
  return std::min({sole.frontM - p.x(), p.x() + sole.backM, yMax - p.y(), p.y() - yMin});
}

bool isInsideSole(const SoleOutline& sole, Side side, const Eigen::Vector2d& p, double marginM) {
  return soleEdgeMarginM(sole, side, p) >= marginM;
}

}  // namespace naokick::model

#include "naokick/kick/sole_clearance.hpp"

#include <algorithm>
#include <limits>

namespace naokick::kick {
namespace {

using Polygon = std::array<Eigen::Vector2d, 4>;

Polygon projected(const std::array<Eigen::Vector3d, 4>& corners) {
  Polygon p;
  for (std::size_t i = 0; i < 4; ++i) p[i] = corners[i].head<2>();
  return p;
}

/// Separating-axis test on the edge normals of two convex quadrilaterals.
bool overlap(const Polygon& a, const Polygon& b) {
  for (const Polygon* poly : {&a, &b}) {
    for (std::size_t i = 0; i < 4; ++i) {
      const Eigen::Vector2d e = (*poly)[(i + 1) % 4] - (*poly)[i];
      const Eigen::Vector2d n(-e.y(), e.x());
      double minA = std::numeric_limits<double>::max(), maxA = -minA, minB = minA, maxB = -minA;
      for (const auto& p : a) {
        minA = std::min(minA, n.dot(p));
        maxA = std::max(maxA, n.dot(p));
      }
      for (const auto& p : b) {
        minB = std::min(minB, n.dot(p));
        maxB = std::max(maxB, n.dot(p));
      }
      if (maxA < minB || maxB < minA) return false;
    }
  }
  return true;
}

}  // namespace

double pointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                            const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-18), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

std::array<Eigen::Vector3d, 4> soleCorners(const SoleOutline& sole, Side side,
                                           const Eigen::Isometry3d& soleInWorld) {
  const double s = model::sideSign(side);  // outer edge is +y for the left foot
  const std::array<Eigen::Vector3d, 4> local = {Eigen::Vector3d(sole.frontM, s * sole.outerM, 0.0),
                                                Eigen::Vector3d(sole.frontM, -s * sole.innerM, 0.0),
                                                Eigen::Vector3d(-sole.backM, -s * sole.innerM, 0.0),
                                                Eigen::Vector3d(-sole.backM, s * sole.outerM, 0.0)};
  std::array<Eigen::Vector3d, 4> out;
  for (std::size_t i = 0; i < 4; ++i) out[i] = soleInWorld * local[i];
  return out;
}

double soleGapM(const SoleOutline& sole, Side sideA, const Eigen::Isometry3d& soleAInWorld,
                Side sideB, const Eigen::Isometry3d& soleBInWorld) {
  const Polygon a = projected(soleCorners(sole, sideA, soleAInWorld));
  const Polygon b = projected(soleCorners(sole, sideB, soleBInWorld));
  if (overlap(a, b)) return 0.0;
  double gap = std::numeric_limits<double>::max();
  for (std::size_t i = 0; i < 4; ++i) {
    for (std::size_t j = 0; j < 4; ++j) {
      gap = std::min(gap, pointSegmentDistance(a[i], b[j], b[(j + 1) % 4]));
      gap = std::min(gap, pointSegmentDistance(b[i], a[j], a[(j + 1) % 4]));
    }
  }
  return gap;
}

double soleHeightAboveGroundM(const SoleOutline& sole, Side side,
                              const Eigen::Isometry3d& soleInWorld) {
  double lowest = std::numeric_limits<double>::max();
  for (const auto& c : soleCorners(sole, side, soleInWorld)) lowest = std::min(lowest, c.z());
  return lowest;
}

}  // namespace naokick::kick

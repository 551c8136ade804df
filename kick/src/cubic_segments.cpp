#include "naokick/kick/cubic_segments.hpp"

#include <fmt/format.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace naokick::kick {
namespace {

struct SegmentTime {
  const CubicCoefficients* c;
  double t;
};

/// Which cubic is active at kick time t, and its own clock.
SegmentTime segmentAt(const CubicSegments& s, double tS) {
  const double t = std::clamp(tS, 0.0, s.durationS());
  if (t < s.toContactS) return {&s.q1, t};
  return {&s.q2, t - s.toContactS};
}

}  // namespace

std::string_view reasonName(SegmentsReason r) {
  switch (r) {
    case SegmentsReason::Ok:
      return "ok";
    case SegmentsReason::InvalidInput:
      return "invalid-input";
    case SegmentsReason::Singular:
      return "singular";
  }
  return "?";
}

Eigen::Matrix<double, 8, 8> segmentSystemMatrix(double toContactS, double afterContactS) {
  const double tk = toContactS;
  const double tf = afterContactS;
  Eigen::Matrix<double, 8, 8> a;
  // clang-format off
  // Unknowns [a10 a11 a12 a13 | a20 a21 a22 a23]; one row per equation.
  a << 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,                    // (11) q1(0)
      0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,                     // (12) q1′(0)
      0.0, 0.0, 0.0, 0.0, 1.0, tf, tf * tf, tf * tf * tf,         // (13) q2(t_f)
      0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 2.0 * tf, 3.0 * tf * tf,      // (14) q2′(t_f)
      0.0, 1.0, 2.0 * tk, 3.0 * tk * tk, 0.0, -1.0, 0.0, 0.0,     // (16) q1′(t_k) − q2′(0)
      0.0, 0.0, 2.0, 6.0 * tk, 0.0, 0.0, -2.0, 0.0,               // (17) q1″(t_k) − q2″(0)
      1.0, tk, tk * tk, tk * tk * tk, -1.0, 0.0, 0.0, 0.0,        // (15) q1(t_k) − q2(0)
      1.0, tk, tk * tk, tk * tk * tk, 0.0, 0.0, 0.0, 0.0;         // (15) q1(t_k)
  // clang-format on
  return a;
}

CubicSegmentsResult solveCubicSegments(const Eigen::Vector3d& startInRobotM,
                                       const Eigen::Vector3d& contactInRobotM,
                                       const Eigen::Vector3d& endInRobotM, double toContactS,
                                       double afterContactS) {
  CubicSegmentsResult out;
  if (!std::isfinite(toContactS) || !std::isfinite(afterContactS) || toContactS <= 0.0 ||
      afterContactS <= 0.0) {
    out.message =
        fmt::format("t_k = {} s and t_f = {} s must both be positive", toContactS, afterContactS);
    return out;
  }
  if (!startInRobotM.allFinite() || !contactInRobotM.allFinite() || !endInRobotM.allFinite()) {
    out.message = "a via point is not finite";
    return out;
  }
  const Eigen::Matrix<double, 8, 8> a = segmentSystemMatrix(toContactS, afterContactS);
  Eigen::Matrix<double, 8, 3> rhs = Eigen::Matrix<double, 8, 3>::Zero();
  rhs.row(0) = startInRobotM.transpose();
  rhs.row(2) = endInRobotM.transpose();
  rhs.row(7) = contactInRobotM.transpose();
  const Eigen::FullPivLU<Eigen::Matrix<double, 8, 8>> lu(a);
  if (!lu.isInvertible()) {
    out.reason = SegmentsReason::Singular;
    out.message = fmt::format("the system (18) is singular for t_k = {} s, t_f = {} s", toContactS,
                              afterContactS);
    return out;
  }
  const Eigen::Matrix<double, 8, 3> coeffs = lu.solve(rhs);
  out.segments.q1 = coeffs.topRows<4>();
  out.segments.q2 = coeffs.bottomRows<4>();
  out.segments.toContactS = toContactS;
  out.segments.afterContactS = afterContactS;
  out.reason = SegmentsReason::Ok;
  return out;
}

Eigen::Vector3d positionAt(const CubicSegments& s, double tS) {
  const auto [c, t] = segmentAt(s, tS);
  return (c->row(0) + t * (c->row(1) + t * (c->row(2) + t * c->row(3)))).transpose();
}

Eigen::Vector3d velocityAt(const CubicSegments& s, double tS) {
  const auto [c, t] = segmentAt(s, tS);
  return (c->row(1) + t * (2.0 * c->row(2) + 3.0 * t * c->row(3))).transpose();
}

Eigen::Vector3d accelerationAt(const CubicSegments& s, double tS) {
  const auto [c, t] = segmentAt(s, tS);
  return (2.0 * c->row(2) + 6.0 * t * c->row(3)).transpose();
}

double contactSpeed(const CubicSegments& s) {
  const double t = s.toContactS;
  return (s.q1.row(1) + 2.0 * t * s.q1.row(2) + 3.0 * t * t * s.q1.row(3)).norm();
}

}  // namespace naokick::kick

#include "naokick/kick/foot_contact.hpp"

#include <fmt/format.h>

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace naokick::kick {
namespace {

constexpr int kGridIntervals = 256;  // brackets roots closer than ~0.3 mm apart on a 7 cm range
constexpr int kBisections = 60;      // 7 cm / 2^60: far below double resolution
constexpr std::size_t kMaxRoots = 8;

bool isRotation(const Eigen::Matrix3d& r) {
  return r.allFinite() && (r.transpose() * r - Eigen::Matrix3d::Identity()).norm() < 1e-6 &&
         r.determinant() > 0.0;
}

/// (R_sole·(1, −f′(y), 0))·across K = a − f′(y)·b: linear in the contour's slope, zero where
/// the normal is parallel to K.
struct AcrossK {
  const FootContour& contour;
  Side foot;
  double a;
  double b;
  double operator()(double y) const { return a - evaluateContour(contour, foot, y).slope * b; }
};

struct Roots {
  std::array<double, kMaxRoots> y{};
  std::size_t count = 0;
};

/// The zeros of `across` on the contour's range: bracketed on a grid, then bisected.
Roots bracketRoots(const AcrossK& across, const YRangeM& range) {
  Roots roots;
  const double step = (range.maxM - range.minM) / kGridIntervals;
  double y0 = range.minM;
  double g0 = across(y0);
  for (int i = 1; i <= kGridIntervals && roots.count < kMaxRoots; ++i) {
    const double y1 = i == kGridIntervals ? range.maxM : range.minM + i * step;
    const double g1 = across(y1);
    if (g0 == 0.0 || g0 * g1 < 0.0) {
      double lo = y0;
      double hi = y1;
      double glo = g0;
      for (int j = 0; j < kBisections && g0 != 0.0; ++j) {
        const double mid = 0.5 * (lo + hi);
        const double gm = across(mid);
        if ((gm < 0.0) == (glo < 0.0)) {
          lo = mid;
          glo = gm;
        } else {
          hi = mid;
        }
      }
      roots.y[roots.count++] = g0 == 0.0 ? y0 : 0.5 * (lo + hi);
    }
    y0 = y1;
    g0 = g1;
  }
  if (roots.count < kMaxRoots && g0 == 0.0) roots.y[roots.count++] = y0;  // on the range's end
  return roots;
}

struct ChosenRoot {
  bool found = false;
  double y = 0.0;
  bool inner = false;
};

/// Of the roots whose normal faces along K, the inner side's first; on one side, the point
/// farthest along K (the one that would touch the ball first).
ChosenRoot chooseRoot(const Roots& roots, const FootContour& contour, Side foot,
                      const Eigen::Matrix3d& r, const Eigen::Vector3d& k, double contactHeightM) {
  ChosenRoot best;
  double bestReach = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < roots.count; ++i) {
    const ContourSample s = evaluateContour(contour, foot, roots.y[i]);
    if ((r * s.normalInSole).dot(k) <= 0.0) continue;
    const bool inner = model::sideSign(foot) * s.ySoleM <= 0.0;
    const double reach = (r * Eigen::Vector3d(s.xSoleM, s.ySoleM, contactHeightM)).dot(k);
    if (!best.found || (inner && !best.inner) || (inner == best.inner && reach > bestReach)) {
      best = {true, s.ySoleM, inner};
      bestReach = reach;
    }
  }
  return best;
}

}  // namespace

std::string_view reasonName(ContactReason r) {
  switch (r) {
    case ContactReason::Ok:
      return "ok";
    case ContactReason::InvalidInput:
      return "invalid-input";
    case ContactReason::NoMatchInRange:
      return "no-match-in-range";
  }
  return "?";
}

FootContact solveFootContact(const FootContour& contour, Side foot,
                             const Eigen::Matrix3d& soleRotationInRobot,
                             const Eigen::Vector3d& kickDirectionInRobot, double contactHeightM) {
  FootContact out;
  const Eigen::Vector3d kHorizontal(kickDirectionInRobot.x(), kickDirectionInRobot.y(), 0.0);
  if (!kickDirectionInRobot.allFinite() || kHorizontal.norm() < 1e-9 ||
      !std::isfinite(contactHeightM) || contour.coefficientsInU.size() < 2) {
    out.message = "the kick direction has no horizontal part, or an input is not finite";
    return out;
  }
  if (!isRotation(soleRotationInRobot)) {
    out.message = "the sole orientation is not a rotation matrix";
    return out;
  }
  const Eigen::Vector3d k = kHorizontal.normalized();
  const Eigen::Vector3d across(-k.y(), k.x(), 0.0);  // horizontal, orthogonal to K
  const Eigen::Matrix3d& r = soleRotationInRobot;
  // (R·(1, −f′, 0))·across = a − f′·b: linear in the slope f′(y).
  const double a = r.col(0).dot(across);
  const double b = r.col(1).dot(across);
  const YRangeM range = contourRange(contour, foot);
  const Roots roots = bracketRoots(AcrossK{contour, foot, a, b}, range);
  const ChosenRoot best = chooseRoot(roots, contour, foot, r, k, contactHeightM);
  if (!best.found) {
    const double lo = evaluateContour(contour, foot, range.minM).slope;
    const double hi = evaluateContour(contour, foot, range.maxM).slope;
    out.reason = ContactReason::NoMatchInRange;
    out.message = fmt::format(
        "no point of the contour (y {:.4f}…{:.4f} m, slope {:.3f}…{:.3f}) has its normal along "
        "K = ({:.4f}, {:.4f}): it would need slope {}",
        range.minM, range.maxM, std::min(lo, hi), std::max(lo, hi), k.x(), k.y(),
        b != 0.0 ? fmt::format("{:.3f}", a / b) : std::string("±∞"));
    return out;
  }
  const ContourSample s = evaluateContour(contour, foot, best.y);
  out.reason = ContactReason::Ok;
  out.contactInSoleM = {s.xSoleM, s.ySoleM, contactHeightM};
  out.normalInSole = s.normalInSole;
  out.normalInRobot = r * s.normalInSole;
  out.slope = s.slope;
  out.innerSide = best.inner;
  out.normalToKickRad = std::acos(std::clamp(out.normalInRobot.dot(k), -1.0, 1.0));
  return out;
}

}  // namespace naokick::kick

#include "naokick/model/foot_contour.hpp"

#include <fmt/format.h>

#include <Eigen/QR>
#include <algorithm>
#include <cmath>

namespace naokick::model {

std::string_view reasonName(FitReason r) {
  switch (r) {
    case FitReason::Ok:
      return "ok";
    case FitReason::BadDegree:
      return "bad-degree";
    case FitReason::TooFewPoints:
      return "too-few-points";
    case FitReason::NotFinite:
      return "not-finite";
    case FitReason::RankDeficient:
      return "rank-deficient";
  }
  return "?";
}

FootContourFit fitFootContour(const std::vector<Eigen::Vector2d>& pointsInRightSoleM, int degree) {
  FootContourFit fit;
  const auto fail = [&fit](FitReason r, std::string text) {
    fit.reason = r;
    fit.message = std::move(text);
    return fit;
  };
  if (degree < 1 || degree > 8) {
    return fail(FitReason::BadDegree, fmt::format("degree {} is outside 1…8", degree));
  }
  const auto n = static_cast<Eigen::Index>(pointsInRightSoleM.size());
  const Eigen::Index cols = degree + 1;
  if (n < cols) {
    return fail(
        FitReason::TooFewPoints,
        fmt::format("{} points cannot fix a degree-{} polynomial (need {})", n, degree, cols));
  }
  double yMin = pointsInRightSoleM.front().y();
  double yMax = yMin;
  for (const Eigen::Vector2d& p : pointsInRightSoleM) {
    if (!p.allFinite()) return fail(FitReason::NotFinite, "a contour point is not finite");
    yMin = std::min(yMin, p.y());
    yMax = std::max(yMax, p.y());
  }
  if (yMax - yMin < 1e-6) {
    return fail(FitReason::RankDeficient, "the contour points span no range of y");
  }

  FootContour c;
  c.centreM = (yMin + yMax) / 2.0;
  c.halfWidthM = (yMax - yMin) / 2.0;
  c.yMinM = yMin;
  c.yMaxM = yMax;

  // Vandermonde system V·a = x in the scaled variable u.
  Eigen::MatrixXd v(n, cols);
  Eigen::VectorXd x(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector2d& p = pointsInRightSoleM[static_cast<std::size_t>(i)];
    const double u = (p.y() - c.centreM) / c.halfWidthM;
    double uk = 1.0;
    for (Eigen::Index k = 0; k < cols; ++k, uk *= u) v(i, k) = uk;
    x(i) = p.x();
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(v);
  if (qr.rank() < cols) {
    return fail(
        FitReason::RankDeficient,
        fmt::format("only {} distinct values of y for a degree-{} polynomial", qr.rank(), degree));
  }
  c.coefficientsInU = qr.solve(x);
  const Eigen::VectorXd residual = v * c.coefficientsInU - x;
  fit.contour = std::move(c);
  fit.rmsResidualM = std::sqrt(residual.squaredNorm() / static_cast<double>(n));
  fit.maxResidualM = residual.cwiseAbs().maxCoeff();
  fit.reason = FitReason::Ok;
  return fit;
}

YRangeM contourRange(const FootContour& contour, Side foot) {
  if (foot == Side::Right) return {contour.yMinM, contour.yMaxM};
  return {-contour.yMaxM, -contour.yMinM};
}

ContourSample evaluateContour(const FootContour& contour, Side foot, double ySoleM) {
  // The left contour is the mirror: f_L(y) = f_R(−y), f_L′(y) = −f_R′(−y).
  const double yRight = foot == Side::Right ? ySoleM : -ySoleM;
  const double u = (yRight - contour.centreM) / contour.halfWidthM;
  double value = 0.0;
  double dValueDu = 0.0;
  for (Eigen::Index k = contour.coefficientsInU.size() - 1; k >= 0; --k) {  // Horner
    dValueDu = dValueDu * u + value;
    value = value * u + contour.coefficientsInU(k);
  }
  const double slopeRight = dValueDu / contour.halfWidthM;
  ContourSample s;
  s.ySoleM = ySoleM;
  s.xSoleM = value;
  s.slope = foot == Side::Right ? slopeRight : -slopeRight;
  s.normalInSole = Eigen::Vector3d(1.0, -s.slope, 0.0).normalized();
  return s;
}

Eigen::VectorXd powerCoefficients(const FootContour& contour, double soleOriginYM) {
  // x = Σ_j a_j ((y′ − d)/s)^j with d = centre + soleOriginY: expand each power binomially.
  const Eigen::Index n = contour.coefficientsInU.size();
  const double d = contour.centreM + soleOriginYM;
  const double s = contour.halfWidthM;
  Eigen::VectorXd c = Eigen::VectorXd::Zero(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const double aj = contour.coefficientsInU(j) / std::pow(s, static_cast<double>(j));
    double binomial = 1.0;  // C(j, i), built up over i
    for (Eigen::Index i = 0; i <= j; ++i) {
      c(i) += aj * binomial * std::pow(-d, static_cast<double>(j - i));
      binomial = binomial * static_cast<double>(j - i) / static_cast<double>(i + 1);
    }
  }
  return c;
}

}  // namespace naokick::model

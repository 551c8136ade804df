#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "naokick/model/foot_contour.hpp"

namespace naokick::model {
namespace {

// The paper's (8) in {R} of the standing robot, for the right foot: x = f(y_R).
constexpr std::array<double, 5> kPaper8 = {0.03, -4.74, -122.64, -1504.76, -7523.85};  // c0…c4
double paper8(double yR) {
  return (((kPaper8[4] * yR + kPaper8[3]) * yR + kPaper8[2]) * yR + kPaper8[1]) * yR + kPaper8[0];
}
double paper8Slope(double yR) {
  return ((4.0 * kPaper8[4] * yR + 3.0 * kPaper8[3]) * yR + 2.0 * kPaper8[2]) * yR + kPaper8[1];
}
constexpr double kRightSoleYInRobot = -0.05;

/// Points on (8) over y_R ∈ [−0.085, −0.015], in the right sole frame.
std::vector<Eigen::Vector2d> paperPoints(int n, double noiseM = 0.0, unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < n; ++i) {
    const double yR = -0.085 + 0.07 * i / (n - 1);
    const double dx = noiseM > 0.0 ? noiseM * noise(rng) : 0.0;
    points.emplace_back(paper8(yR) + dx, yR - kRightSoleYInRobot);
  }
  return points;
}

TEST(FootContour, FitRecoversEquationEightExactly) {
  const FootContourFit fit = fitFootContour(paperPoints(41), 4);
  ASSERT_TRUE(fit.ok()) << fit.message;
  EXPECT_EQ(fit.contour.degree(), 4);
  EXPECT_LT(fit.maxResidualM, 1e-12);
  EXPECT_NEAR(fit.contour.yMinM, -0.035, 1e-15);
  EXPECT_NEAR(fit.contour.yMaxM, 0.035, 1e-15);
  for (int i = 0; i <= 100; ++i) {
    const double yR = -0.085 + 0.0007 * i;
    const ContourSample s = evaluateContour(fit.contour, Side::Right, yR - kRightSoleYInRobot);
    EXPECT_NEAR(s.xSoleM, paper8(yR), 1e-9) << yR;
    EXPECT_NEAR(s.slope, paper8Slope(yR), 1e-8) << yR;
  }
  // The coefficients of the {R}-frame polynomial are (8)'s.
  const Eigen::VectorXd c = powerCoefficients(fit.contour, kRightSoleYInRobot);
  ASSERT_EQ(c.size(), 5);
  for (Eigen::Index k = 0; k < 5; ++k) {
    EXPECT_NEAR(c(k), kPaper8[static_cast<std::size_t>(k)],
                1e-7 * std::abs(kPaper8[static_cast<std::size_t>(k)]))
        << "c" << k;
  }
  // In the sole frame: f_sole(y) = f(y − 0.05), so f_sole(0) = f(−0.05) is the tip.
  const Eigen::VectorXd cSole = powerCoefficients(fit.contour, 0.0);
  EXPECT_NEAR(cSole(0), paper8(-0.05), 1e-12);
  EXPECT_NEAR(cSole(1), paper8Slope(-0.05), 1e-9);
}

TEST(FootContour, FitWithMeasurementNoiseStaysNearEquationEight) {
  constexpr double kNoiseM = 0.0002;  // 0.2 mm, a careful hand measurement
  const FootContourFit fit = fitFootContour(paperPoints(141, kNoiseM, 7), 4);
  ASSERT_TRUE(fit.ok()) << fit.message;
  EXPECT_NEAR(fit.rmsResidualM, kNoiseM, 0.3 * kNoiseM);  // the fit absorbs no noise
  double maxError = 0.0;
  for (int i = 0; i <= 100; ++i) {
    const double yR = -0.085 + 0.0007 * i;
    maxError = std::max(
        maxError,
        std::abs(evaluateContour(fit.contour, Side::Right, yR - kRightSoleYInRobot).xSoleM -
                 paper8(yR)));
  }
  EXPECT_LT(maxError, kNoiseM);
  // Where the kicks happen (the inner half near the tip) the slope is within a few degrees.
  for (double yR : {-0.05, -0.04, -0.03}) {
    const double s = evaluateContour(fit.contour, Side::Right, yR - kRightSoleYInRobot).slope;
    EXPECT_NEAR(std::atan(s), std::atan(paper8Slope(yR)), 0.05) << yR;
  }
}

TEST(FootContour, LeftFootIsTheMirrorImage) {
  const FootContourFit fit = fitFootContour(paperPoints(29), 4);
  ASSERT_TRUE(fit.ok());
  const YRangeM r = contourRange(fit.contour, Side::Right);
  const YRangeM l = contourRange(fit.contour, Side::Left);
  EXPECT_DOUBLE_EQ(l.minM, -r.maxM);
  EXPECT_DOUBLE_EQ(l.maxM, -r.minM);
  for (double y = -0.035; y <= 0.035; y += 0.005) {
    const ContourSample right = evaluateContour(fit.contour, Side::Right, y);
    const ContourSample left = evaluateContour(fit.contour, Side::Left, -y);
    EXPECT_DOUBLE_EQ(left.xSoleM, right.xSoleM);
    EXPECT_DOUBLE_EQ(left.slope, -right.slope);
    EXPECT_DOUBLE_EQ(left.normalInSole.y(), -right.normalInSole.y());
  }
}

TEST(FootContour, NormalIsOutwardUnitAndOrthogonalToTheTangent) {
  const FootContourFit fit = fitFootContour(paperPoints(29), 4);
  ASSERT_TRUE(fit.ok());
  for (Side side : {Side::Left, Side::Right}) {
    for (double y = -0.035; y <= 0.035; y += 0.0035) {
      const ContourSample s = evaluateContour(fit.contour, side, y);
      const Eigen::Vector3d tangent(s.slope, 1.0, 0.0);  // d(x, y)/dy
      EXPECT_NEAR(s.normalInSole.norm(), 1.0, 1e-15);
      EXPECT_NEAR(s.normalInSole.dot(tangent), 0.0, 1e-14);
      EXPECT_GT(s.normalInSole.x(), 0.0);  // forward, out of the foot
      EXPECT_EQ(s.normalInSole.z(), 0.0);
    }
  }
}

TEST(FootContour, BadFitsSayWhy) {
  const std::vector<Eigen::Vector2d> points = paperPoints(29);
  EXPECT_EQ(fitFootContour(points, 0).reason, FitReason::BadDegree);
  EXPECT_EQ(fitFootContour(points, 9).reason, FitReason::BadDegree);
  const FootContourFit few = fitFootContour({points.begin(), points.begin() + 4}, 4);
  EXPECT_EQ(few.reason, FitReason::TooFewPoints);
  EXPECT_FALSE(few.message.empty());
  std::vector<Eigen::Vector2d> same(6, Eigen::Vector2d(0.1, 0.01));
  EXPECT_EQ(fitFootContour(same, 2).reason, FitReason::RankDeficient);
  std::vector<Eigen::Vector2d> twoYs = {{0.1, 0.0}, {0.1, 0.0}, {0.09, 0.02}, {0.09, 0.02}};
  EXPECT_EQ(fitFootContour(twoYs, 2).reason, FitReason::RankDeficient);
  std::vector<Eigen::Vector2d> bad = points;
  bad[3].x() = std::nan("");
  EXPECT_EQ(fitFootContour(bad, 4).reason, FitReason::NotFinite);
  EXPECT_EQ(reasonName(FitReason::TooFewPoints), "too-few-points");
}

}  // namespace
}  // namespace naokick::model

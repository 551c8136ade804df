#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <random>

#include "naokick/kick/cubic_segments.hpp"
#include "naokick/kick/kick_geometry.hpp"

namespace naokick::kick {
namespace {

/// The eight constraints (11)–(17) on the coefficients themselves, each axis; q2's own clock.
void expectAllEightConstraints(const CubicSegments& s, const Eigen::Vector3d& p0,
                               const Eigen::Vector3d& pk, const Eigen::Vector3d& pf) {
  const double tk = s.toContactS;
  const double tf = s.afterContactS;
  const auto q = [](const CubicCoefficients& c, double t) -> Eigen::Vector3d {
    return (c.row(0) + c.row(1) * t + c.row(2) * t * t + c.row(3) * t * t * t).transpose();
  };
  const auto dq = [](const CubicCoefficients& c, double t) -> Eigen::Vector3d {
    return (c.row(1) + 2.0 * c.row(2) * t + 3.0 * c.row(3) * t * t).transpose();
  };
  const auto ddq = [](const CubicCoefficients& c, double t) -> Eigen::Vector3d {
    return (2.0 * c.row(2) + 6.0 * c.row(3) * t).transpose();
  };
  constexpr double kTol = 1e-9;
  EXPECT_LT((q(s.q1, 0.0) - p0).norm(), kTol) << "(11)";
  EXPECT_LT(dq(s.q1, 0.0).norm(), kTol) << "(12)";
  EXPECT_LT((q(s.q2, tf) - pf).norm(), kTol) << "(13)";
  EXPECT_LT(dq(s.q2, tf).norm(), kTol) << "(14)";
  EXPECT_LT((q(s.q1, tk) - pk).norm(), kTol) << "(15) q1(t_k)";
  EXPECT_LT((q(s.q2, 0.0) - pk).norm(), kTol) << "(15) q2(0)";
  EXPECT_LT((dq(s.q1, tk) - dq(s.q2, 0.0)).norm(), kTol) << "(16)";
  EXPECT_LT((ddq(s.q1, tk) - ddq(s.q2, 0.0)).norm(), kTol) << "(17)";
  // The whole-kick clock gives the same values.
  EXPECT_LT((positionAt(s, 0.0) - p0).norm(), kTol);
  EXPECT_LT((positionAt(s, tk) - pk).norm(), kTol);
  EXPECT_LT((positionAt(s, tk + tf) - pf).norm(), kTol);
  EXPECT_LT(velocityAt(s, tk + tf).norm(), kTol);
  EXPECT_NEAR(contactSpeed(s), velocityAt(s, tk).norm(), kTol);
  EXPECT_LT((accelerationAt(s, tk - 1e-12) - accelerationAt(s, tk)).norm(), 1e-6);
}

TEST(CubicSegments, RandomInputsMeetAllEightConstraints) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> pos(-0.2, 0.2);
  std::uniform_real_distribution<double> time(0.05, 1.0);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d p0(pos(rng), pos(rng), pos(rng));
    const Eigen::Vector3d pk(pos(rng), pos(rng), pos(rng));
    const Eigen::Vector3d pf(pos(rng), pos(rng), pos(rng));
    const double tk = time(rng);
    const double tf = time(rng);
    const CubicSegmentsResult r = solveCubicSegments(p0, pk, pf, tk, tf);
    ASSERT_TRUE(r.ok()) << r.message;
    expectAllEightConstraints(r.segments, p0, pk, pf);
  }
}

TEST(CubicSegments, TableIIMeetsAllEightConstraintsAndStaysInTheVerticalPlaneOfK) {
  const double theta = kickAngleRad({0.15, -0.05, 0.0325}, {2.0, 0.6, 0.0325});
  const Eigen::Vector3d k = kickDirection(theta);
  const Eigen::Vector3d pk = ballContactPoint({0.15, -0.05, 0.0325}, theta, 0.0325);
  const Eigen::Vector3d p0 = pk - 0.05 * k + Eigen::Vector3d(0, 0, 0.02);
  const Eigen::Vector3d pf = pk + 0.04 * k + Eigen::Vector3d(0, 0, 0.01);
  const CubicSegmentsResult r = solveCubicSegments(p0, pk, pf, 0.10, 0.10);
  ASSERT_TRUE(r.ok()) << r.message;
  expectAllEightConstraints(r.segments, p0, pk, pf);
  const Eigen::Vector3d across(-k.y(), k.x(), 0.0);
  for (int i = 0; i <= 100; ++i) {
    const double t = r.segments.durationS() * i / 100.0;
    EXPECT_NEAR((positionAt(r.segments, t) - pk).dot(across), 0.0, 1e-12) << t;
    EXPECT_NEAR(velocityAt(r.segments, t).dot(across), 0.0, 1e-12) << t;
  }
  EXPECT_GT(velocityAt(r.segments, 0.10).dot(k), 0.0);  // moving toward the target at contact
}

TEST(CubicSegments, SystemMatrixIsTheEightEquations) {
  const Eigen::Matrix<double, 8, 8> a = segmentSystemMatrix(0.1, 0.15);
  EXPECT_GT(std::abs(a.determinant()), 0.0);
  // Known coefficients reproduce the right-hand side [q1(0) 0 q2(t_f) 0 0 0 0 q1(t_k)].
  const CubicSegmentsResult r =
      solveCubicSegments({0.01, 0, 0}, {0.05, 0, 0}, {0.09, 0, 0}, 0.1, 0.15);
  ASSERT_TRUE(r.ok());
  Eigen::Matrix<double, 8, 1> x;
  x << r.segments.q1.col(0), r.segments.q2.col(0);
  Eigen::Matrix<double, 8, 1> rhs;
  rhs << 0.01, 0, 0.09, 0, 0, 0, 0, 0.05;
  EXPECT_LT((a * x - rhs).norm(), 1e-12);
  EXPECT_NEAR(r.segments.q1(1, 0), 0.0, 1e-15);  // a11 = 0, (12)
}

TEST(CubicSegments, TimeOutsideTheKickIsClamped) {
  const CubicSegmentsResult r = solveCubicSegments({0, 0, 0}, {0.05, 0, 0}, {0.09, 0, 0}, 0.1, 0.1);
  ASSERT_TRUE(r.ok());
  EXPECT_LT((positionAt(r.segments, -1.0) - Eigen::Vector3d::Zero()).norm(), 1e-15);
  EXPECT_LT((positionAt(r.segments, 5.0) - Eigen::Vector3d(0.09, 0, 0)).norm(), 1e-12);
}

TEST(CubicSegments, BadTimingIsRefusedWithAReason) {
  const Eigen::Vector3d p(0, 0, 0);
  for (const auto& [tk, tf] : {std::pair{0.0, 0.1},
                               {0.1, 0.0},
                               {-0.1, 0.1},
                               {std::nan(""), 0.1},
                               {0.1, std::numeric_limits<double>::infinity()}}) {
    const CubicSegmentsResult r = solveCubicSegments(p, p, p, tk, tf);
    EXPECT_EQ(r.reason, SegmentsReason::InvalidInput) << tk << " " << tf;
    EXPECT_FALSE(r.message.empty());
    EXPECT_TRUE(r.segments.q1.allFinite());
  }
  const Eigen::Vector3d nan(std::nan(""), 0, 0);
  EXPECT_EQ(solveCubicSegments(nan, p, p, 0.1, 0.1).reason, SegmentsReason::InvalidInput);
}

}  // namespace
}  // namespace naokick::kick

#pragma once
// Shared data for the DMS tests: a smooth, mildly nonlinear 2-D → 2-D map standing in for the
// camera's pixel → ground relation (a radial distortion plus a perspective-like stretch).

#include <Eigen/Core>
#include <cmath>
#include <random>

namespace naokick::dms::test {

/// Pixel-like (u, v) in [0, 640] × [0, 480] → ground-like (x, y) in metres.
inline Eigen::Vector2d groundOf(double u, double v) {
  const double a = (u - 320.0) / 320.0;
  const double b = (v - 240.0) / 240.0;
  const double r2 = a * a + b * b;
  const double k = 1.0 + 0.15 * r2;                    // mild radial distortion
  const double x = 0.9 - 0.45 * b * k + 0.05 * b * b;  // nearer at the bottom of the image
  const double y = -0.5 * a * k * (1.0 + 0.3 * (1.0 - b) / 2.0);
  return {x, y};
}

/// n samples drawn uniformly over the image from a fixed seed; rows are samples.
inline void makeSet(int n, unsigned seed, Eigen::MatrixXd& inputs, Eigen::MatrixXd& targets) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> du(0.0, 640.0);
  std::uniform_real_distribution<double> dv(0.0, 480.0);
  inputs.resize(n, 2);
  targets.resize(n, 2);
  for (int i = 0; i < n; ++i) {
    const double u = du(rng);
    const double v = dv(rng);
    inputs.row(i) << u, v;
    targets.row(i) = groundOf(u, v).transpose();
  }
}

}  // namespace naokick::dms::test

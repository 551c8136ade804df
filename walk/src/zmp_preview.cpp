#include "naokick/walk/zmp_preview.hpp"

#include <Eigen/Dense>
#include <algorithm>

namespace naokick::walk {
namespace {

constexpr double kGravity = 9.81;

struct CartTable {
  Eigen::Matrix3d a;
  Eigen::Vector3d b;
  Eigen::RowVector3d c;
};

CartTable cartTable(double dt, double zc) {
  CartTable m;
  m.a << 1.0, dt, dt * dt / 2.0, 0.0, 1.0, dt, 0.0, 0.0, 1.0;
  m.b << dt * dt * dt / 6.0, dt * dt / 2.0, dt;
  m.c << 1.0, 0.0, -zc / kGravity;
  return m;
}

/// The discrete Riccati equation's fixed point, by iteration (3×3: a few thousand steps at most).
Eigen::Matrix3d riccati(const CartTable& m, const Eigen::Matrix3d& q, double r) {
  Eigen::Matrix3d p = q;
  for (int it = 0; it < 20000; ++it) {
    const double s = r + m.b.dot(p * m.b);
    const Eigen::Matrix3d next = q + m.a.transpose() * p * m.a -
                                 (m.a.transpose() * p * m.b) * (m.b.transpose() * p * m.a) / s;
    const double change = (next - p).cwiseAbs().maxCoeff();
    p = next;
    if (change < 1e-12 * std::max(1.0, p.cwiseAbs().maxCoeff())) break;
  }
  return p;
}

}  // namespace

PreviewGains previewGains(double dtS, double comHeightM, std::size_t horizon,
                          const PreviewWeights& w) {
  const CartTable m = cartTable(dtS, comHeightM);
  const Eigen::Matrix3d q = m.c.transpose() * w.trackingWeight * m.c;
  const Eigen::Matrix3d p = riccati(m, q, w.jerkWeight);
  const double s = w.jerkWeight + m.b.dot(p * m.b);
  PreviewGains g{dtS, comHeightM, (m.b.transpose() * p * m.a) / s, {}};
  const Eigen::Matrix3d closed = m.a - m.b * g.stateGain;
  // f_j = B' ((A − BK)')^{j−1} C' Q / s
  Eigen::Vector3d x = m.c.transpose() * w.trackingWeight;
  g.previewGain.reserve(horizon);
  for (std::size_t j = 0; j < horizon; ++j) {
    g.previewGain.push_back(m.b.dot(x) / s);
    x = closed.transpose() * x;
  }
  return g;
}

std::vector<Eigen::Vector3d> comForZmp(const PreviewGains& g, const std::vector<double>& ref,
                                       double startM) {
  return comForZmp(g, ref, Eigen::Vector3d(startM, 0.0, 0.0));
}

std::vector<Eigen::Vector3d> comForZmp(const PreviewGains& g, const std::vector<double>& ref,
                                       const Eigen::Vector3d& start) {
  const CartTable m = cartTable(g.dtS, g.comHeightM);
  std::vector<Eigen::Vector3d> out;
  out.reserve(ref.size());
  Eigen::Vector3d x = start;
  const std::size_t last = ref.empty() ? 0 : ref.size() - 1;
  for (std::size_t k = 0; k < ref.size(); ++k) {
    out.push_back(x);
    double u = -g.stateGain.dot(x);
    for (std::size_t j = 0; j < g.previewGain.size(); ++j) {
      u += g.previewGain[j] * ref[std::min(k + j + 1, last)];
    }
    x = m.a * x + m.b * u;
  }
  return out;
}

double zmpOf(const PreviewGains& g, const Eigen::Vector3d& com) {
  return com.x() - g.comHeightM / kGravity * com.z();
}

}  // namespace naokick::walk

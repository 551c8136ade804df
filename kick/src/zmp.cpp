#include "naokick/kick/zmp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "second_difference.hpp"

namespace naokick::kick {

namespace {
constexpr double kGravityMps2 = 9.81;
}

UpperBody upperBodyOf(const model::RobotModel& m, const model::JointAngles& q) {
  using lola::Joint;
  const auto head = model::headLinkFramesInTorso(m, q[Joint::HeadYaw], q[Joint::HeadPitch]);
  UpperBody u;
  u.massKg = m.torso.massKg + m.neck.massKg + m.head.massKg;
  u.comInTorsoM = (m.torso.massKg * m.torso.comM + m.neck.massKg * (head[0] * m.neck.comM) +
                   m.head.massKg * (head[1] * m.head.comM)) /
                  u.massKg;
  return u;
}

MassPoints massPointsOf(const model::RobotModel& m, const UpperBody& upper,
                        const Eigen::Isometry3d& torsoInRobot, const model::JointAngles& q) {
  MassPoints out;
  out.positionM[0] = torsoInRobot * upper.comInTorsoM;
  out.massKg[0] = upper.massKg;
  std::size_t k = 1;
  for (const model::Side side : {model::Side::Left, model::Side::Right}) {
    const std::size_t s = side == model::Side::Left ? 0 : 1;
    const auto leg = model::legLinkFramesInTorso(m, side, model::legAngles(q, side));
    for (std::size_t i = 0; i < model::kLegLinkCount; ++i, ++k) {
      out.positionM[k] = torsoInRobot * (leg[i] * m.leg[s][i].comM);
      out.massKg[k] = m.leg[s][i].massKg;
    }
    const auto arm = model::armLinkFramesInTorso(m, side, model::armAngles(q, side));
    for (std::size_t i = 0; i < model::kArmLinkCount; ++i, ++k) {
      out.positionM[k] = torsoInRobot * (arm[i] * m.arm[s][i].comM);
      out.massKg[k] = m.arm[s][i].massKg;
    }
  }
  return out;
}

ZmpSample zmpAt(const MassPoints& p0, double t0, const MassPoints& p1, double t1,
                const MassPoints& p2, double t2) {
  const double h1 = t1 - t0;
  const double h2 = t2 - t1;
  Eigen::Vector2d numerator = Eigen::Vector2d::Zero();
  double normal = 0.0;
  std::array<Eigen::Vector3d, MassPoints::kCount> accel{};
  for (std::size_t i = 0; i < MassPoints::kCount; ++i) {
    const Eigen::Vector3d& x = p1.positionM[i];
    accel[i] = secondDifference(p0.positionM[i], x, p2.positionM[i], h1, h2);
    const double m = p1.massKg[i];
    const double vertical = m * (accel[i].z() + kGravityMps2);
    numerator += vertical * x.head<2>() - m * x.z() * accel[i].head<2>();
    normal += vertical;
  }
  ZmpSample out;
  out.normalForceN = normal;
  out.zmpM = numerator / normal;
  for (std::size_t i = 0; i < MassPoints::kCount; ++i) {
    const Eigen::Vector2d r = p1.positionM[i].head<2>() - out.zmpM;
    out.yawMomentNm += p1.massKg[i] * (r.x() * accel[i].y() - r.y() * accel[i].x());
  }
  return out;
}

SupportPolygon doubleSupportPolygon(const model::SoleOutline& sole, const Eigen::Isometry3d& left,
                                    const Eigen::Isometry3d& right) {
  std::vector<Eigen::Vector2d> corners;
  for (const model::Side side : {model::Side::Left, model::Side::Right}) {
    const Eigen::Isometry3d& frame = side == model::Side::Left ? left : right;
    const double sign = model::sideSign(side);  // the inner edge toward the other foot
    for (const double x : {sole.frontM, -sole.backM}) {
      for (const double y : {sign * sole.outerM, -sign * sole.innerM}) {
        corners.push_back((frame * Eigen::Vector3d(x, y, 0.0)).head<2>());
      }
    }
  }
  // Andrew's monotone chain, counter-clockwise.
  std::sort(corners.begin(), corners.end(), [](const auto& a, const auto& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  const auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a,
                        const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  SupportPolygon hull(2 * corners.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < corners.size(); ++i) {  // lower hull
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], corners[i]) <= 0.0) --k;
    hull[k++] = corners[i];
  }
  for (std::size_t i = corners.size() - 1, lower = k + 1; i-- > 0;) {  // upper hull
    while (k >= lower && cross(hull[k - 2], hull[k - 1], corners[i]) <= 0.0) --k;
    hull[k++] = corners[i];
  }
  hull.resize(k - 1);
  return hull;
}

double polygonMarginM(const SupportPolygon& polygon, const Eigen::Vector2d& p) {
  double margin = std::numeric_limits<double>::max();
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d edge = polygon[(i + 1) % polygon.size()] - a;
    // Counter-clockwise: the inside is to the left of each edge.
    const double left = (edge.x() * (p.y() - a.y()) - edge.y() * (p.x() - a.x())) / edge.norm();
    margin = std::min(margin, left);
  }
  return margin;
}

double soleYawFrictionArmM(const model::SoleOutline& sole, double mu) {
  // The mean distance from the centre over a 20 × 20 grid of the outline's rectangle.
  constexpr int kCells = 20;
  const double length = sole.frontM + sole.backM;
  const double width = sole.innerM + sole.outerM;
  double sum = 0.0;
  for (int i = 0; i < kCells; ++i) {
    for (int j = 0; j < kCells; ++j) {
      const double x = ((i + 0.5) / kCells - 0.5) * length;
      const double y = ((j + 0.5) / kCells - 0.5) * width;
      sum += std::hypot(x, y);
    }
  }
  return mu * sum / (kCells * kCells);
}

}  // namespace naokick::kick

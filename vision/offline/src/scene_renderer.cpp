#include "naokick/vision_offline/scene_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <opencv2/calib3d.hpp>

namespace naokick::vision {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Colour {
  double b, g, r;
};

Colour scale(const Colour& c, double s) { return {c.b * s, c.g * s, c.r * s}; }

/// A small integer hash → [0, 1): the field's texture, a fixed function of the ground point.
double hash01(std::int64_t x, std::int64_t y) {
  std::uint64_t h = static_cast<std::uint64_t>(x) * 0x9E3779B97F4A7C15ull ^
                    (static_cast<std::uint64_t>(y) + 0x632BE59BD9B4E019ull) * 0xC2B2AE3D27D4EB4Full;
  h ^= h >> 29;
  h *= 0xBF58476D1CE4E5B9ull;
  h ^= h >> 32;
  return static_cast<double>(h >> 11) * (1.0 / 9007199254740992.0);
}

double segmentDistance(const Eigen::Vector2d& p, const LineSegment& s) {
  const Eigen::Vector2d ab = s.b - s.a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - s.a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (s.a + t * ab)).norm();
}

/// Nearest t > 0 where the ray o + t d (|d| = 1) meets the sphere, or +inf.
double hitSphere(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& c,
                 double r) {
  const Eigen::Vector3d oc = o - c;
  const double b = oc.dot(d);
  const double disc = b * b - (oc.squaredNorm() - r * r);
  if (disc < 0.0) return kInf;
  const double t = -b - std::sqrt(disc);
  return t > 0.0 ? t : kInf;
}

/// Nearest t > 0 where the ray meets the finite cylinder of axis p0 + s a (s in [0, len]).
double hitCylinder(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& p0,
                   const Eigen::Vector3d& a, double len, double r) {
  const Eigen::Vector3d w = o - p0;
  const Eigen::Vector3d dp = d - d.dot(a) * a;
  const Eigen::Vector3d wp = w - w.dot(a) * a;
  const double qa = dp.squaredNorm();
  if (qa < 1e-15) return kInf;
  const double qb = wp.dot(dp);
  const double disc = qb * qb - qa * (wp.squaredNorm() - r * r);
  if (disc < 0.0) return kInf;
  const double t = (-qb - std::sqrt(disc)) / qa;
  if (t <= 0.0) return kInf;
  const double s = (w + t * d).dot(a);
  return (s >= 0.0 && s <= len) ? t : kInf;
}

struct Cylinder {
  Eigen::Vector3d p0;
  Eigen::Vector3d axis;
  double len;
  double r;
};

/// The goal's posts and crossbar, and the poles: everything white that stands up.
std::vector<Cylinder> solidCylinders(const Scene& scene) {
  std::vector<Cylinder> out;
  for (const Pole& p : scene.poles)
    out.push_back({Eigen::Vector3d(p.baseR.x(), p.baseR.y(), 0.0), Eigen::Vector3d::UnitZ(),
                   p.heightM, p.radiusM});
  if (!scene.goal) return out;
  const Goal& g = *scene.goal;
  const double top = g.heightM + g.postRadiusM;
  const Eigen::Vector3d l(g.leftPostR.x(), g.leftPostR.y(), 0.0);
  const Eigen::Vector3d r(g.rightPostR.x(), g.rightPostR.y(), 0.0);
  out.push_back({l, Eigen::Vector3d::UnitZ(), top, g.postRadiusM});
  out.push_back({r, Eigen::Vector3d::UnitZ(), top, g.postRadiusM});
  const Eigen::Vector3d lh = l + Eigen::Vector3d(0, 0, g.heightM);
  const Eigen::Vector3d rh = r + Eigen::Vector3d(0, 0, g.heightM);
  out.push_back({lh, (rh - lh).normalized(), (rh - lh).norm(), g.postRadiusM});
  return out;
}

const Eigen::Vector3d kLight = Eigen::Vector3d(0.3, 0.2, 1.0).normalized();

}  // namespace

Scene splScene(double robotFieldXM, double robotFieldYM, double robotHeadingRad,
               std::optional<Eigen::Vector2d> ballR) {
  // Field frame → {R}: p_R = Rot(−heading) (p_F − robot).
  const double c = std::cos(robotHeadingRad);
  const double s = std::sin(robotHeadingRad);
  const Eigen::Vector2d robot(robotFieldXM, robotFieldYM);
  auto toR = [&](double x, double y) {
    const Eigen::Vector2d d = Eigen::Vector2d(x, y) - robot;
    return Eigen::Vector2d(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
  };
  Scene scene;
  auto line = [&](double x0, double y0, double x1, double y1) {
    scene.lines.push_back({toR(x0, y0), toR(x1, y1)});
  };
  const double hx = 4.5, hy = 3.0;
  line(-hx, -hy, hx, -hy);
  line(-hx, hy, hx, hy);
  line(-hx, -hy, -hx, hy);
  line(hx, -hy, hx, hy);
  line(0, -hy, 0, hy);
  for (double side : {1.0, -1.0}) {
    const double gx = side * hx;
    line(gx, -1.1, gx - side * 0.6, -1.1);  // goal area 0.6 × 2.2
    line(gx, 1.1, gx - side * 0.6, 1.1);
    line(gx - side * 0.6, -1.1, gx - side * 0.6, 1.1);
    line(gx, -2.0, gx - side * 1.65, -2.0);  // penalty area 1.65 × 4.0
    line(gx, 2.0, gx - side * 1.65, 2.0);
    line(gx - side * 1.65, -2.0, gx - side * 1.65, 2.0);
    const double px = gx - side * 1.3;  // penalty mark: a 0.1 m cross
    line(px - 0.05, 0, px + 0.05, 0);
    line(px, -0.05, px, 0.05);
  }
  constexpr int kCircleSegments = 48;
  for (int i = 0; i < kCircleSegments; ++i) {
    const double a0 = 2.0 * std::numbers::pi * i / kCircleSegments;
    const double a1 = 2.0 * std::numbers::pi * (i + 1) / kCircleSegments;
    line(0.75 * std::cos(a0), 0.75 * std::sin(a0), 0.75 * std::cos(a1), 0.75 * std::sin(a1));
  }
  scene.goal = Goal{toR(hx, 0.8), toR(hx, -0.8), 0.05, 0.8};
  scene.ballR = ballR;
  return scene;
}

SceneRenderer::SceneRenderer(const CameraView& view) : view_(view) {
  const Intrinsics& k = view_.calibration.intrinsics;
  const Distortion& d = view_.calibration.distortion;
  std::vector<cv::Point2d> grid;
  grid.reserve(static_cast<std::size_t>(k.width) * k.height);
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u) grid.emplace_back(u, v);
  std::vector<cv::Point2d> undist;
  const cv::Matx33d camera(k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
  const cv::Matx<double, 1, 5> coeffs(d.k1, d.k2, d.p1, d.p2, d.k3);
  cv::undistortPoints(
      grid, undist, camera, coeffs, cv::noArray(), cv::noArray(),
      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-12));
  raysCv_.resize(undist.size());
  for (std::size_t i = 0; i < undist.size(); ++i)
    raysCv_[i] = Eigen::Vector3d(undist[i].x, undist[i].y, 1.0).normalized();
}

void SceneRenderer::setCameraInRobot(const Eigen::Isometry3d& cameraInRobot) {
  view_.cameraInRobot = cameraInRobot;
}

GroundTruth SceneRenderer::truth(const Scene& scene) const {
  GroundTruth t;
  const Intrinsics& k = view_.calibration.intrinsics;
  const Eigen::Vector3d o = view_.cameraInRobot.translation();
  if (scene.goal) {
    t.hasGoal = true;
    t.postBaseR[0] = {scene.goal->leftPostR.x(), scene.goal->leftPostR.y(), 0.0};
    t.postBaseR[1] = {scene.goal->rightPostR.x(), scene.goal->rightPostR.y(), 0.0};
    for (int i = 0; i < 2; ++i) t.postBasePx[i] = projectToPixel(view_, t.postBaseR[i]);
  }
  if (!scene.ballR) return t;
  const double r = scene.ballRadiusM;
  t.ballCentreR = {scene.ballR->x(), scene.ballR->y(), r};
  t.ballCentrePx = projectToPixel(view_, t.ballCentreR);
  if (!t.ballCentrePx) return t;
  // The silhouette: the cone of rays tangent to the sphere, projected through the distortion.
  const Eigen::Vector3d toBall = t.ballCentreR - o;
  const double dist = toBall.norm();
  if (dist <= r) return t;
  const Eigen::Vector3d axis = toBall / dist;
  const Eigen::Vector3d e1 = axis.unitOrthogonal();
  const Eigen::Vector3d e2 = axis.cross(e1);
  const double sinA = r / dist;
  const double cosA = std::sqrt(1.0 - sinA * sinA);
  bool inside = true;
  constexpr int kSamples = 90;
  for (int i = 0; i < kSamples && inside; ++i) {
    const double phi = 2.0 * std::numbers::pi * i / kSamples;
    const Eigen::Vector3d ray = cosA * axis + sinA * (std::cos(phi) * e1 + std::sin(phi) * e2);
    const std::optional<Pixel> p = projectToPixel(view_, o + ray);
    inside = p && p->u >= 1.0 && p->u <= k.width - 2.0 && p->v >= 1.0 && p->v <= k.height - 2.0;
  }
  // Unoccluded: no goal part or pole in front of the ball along the centre ray.
  if (inside) {
    const double tBall = hitSphere(o, axis, t.ballCentreR, r);
    for (const Cylinder& c : solidCylinders(scene))
      if (hitCylinder(o, axis, c.p0, c.axis, c.len, c.r) < tBall) inside = false;
  }
  t.ballFullyVisible = inside;
  return t;
}

namespace {

constexpr Colour kGreen{45.0, 140.0, 55.0};
constexpr Colour kWhite{235.0, 235.0, 235.0};
constexpr Colour kRed{35.0, 30.0, 205.0};
constexpr Colour kBackground{115.0, 105.0, 100.0};  // a grey hall wall, darker than white

/// The scene as the rays meet it, prepared once per frame.
struct SceneSolids {
  struct Box {
    double x0, y0, x1, y1;
  };

  explicit SceneSolids(const Scene& s)
      : scene(s),
        cylinders(solidCylinders(s)),
        halfLine(s.lineWidthM / 2.0),
        ballC(s.ballR ? Eigen::Vector3d(s.ballR->x(), s.ballR->y(), s.ballRadiusM)
                      : Eigen::Vector3d::Zero()) {
    boxes.reserve(s.lines.size());
    for (const LineSegment& l : s.lines)
      boxes.push_back({std::min(l.a.x(), l.b.x()) - halfLine, std::min(l.a.y(), l.b.y()) - halfLine,
                       std::max(l.a.x(), l.b.x()) + halfLine,
                       std::max(l.a.y(), l.b.y()) + halfLine});
  }

  const Scene& scene;
  std::vector<Cylinder> cylinders;
  double halfLine;
  Eigen::Vector3d ballC;   // the ball's centre, zero without a ball
  std::vector<Box> boxes;  // each line's bounding box widened by half a line width: a quick reject
};

/// The field's colour at ground point p: a white line, or striped, grainy grass.
Colour groundColour(const SceneSolids& solids, const Eigen::Vector2d& p) {
  const std::vector<LineSegment>& lines = solids.scene.lines;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const SceneSolids::Box& b = solids.boxes[i];
    if (p.x() < b.x0 || p.x() > b.x1 || p.y() < b.y0 || p.y() > b.y1) continue;
    if (segmentDistance(p, lines[i]) <= solids.halfLine)
      return scale(kWhite,
                   0.97 + 0.03 * hash01(std::llround(p.x() * 100), std::llround(p.y() * 100)));
  }
  const double stripe = (static_cast<std::int64_t>(std::floor(p.x() / 0.5)) & 1) ? 1.06 : 0.94;
  const double grain = 0.85 + 0.3 * hash01(static_cast<std::int64_t>(std::floor(p.x() * 80.0)),
                                           static_cast<std::int64_t>(std::floor(p.y() * 80.0)));
  return scale(kGreen, stripe * grain);
}

/// The colour of the nearest thing the ray o + t d meets: ground, a post or pole, or the ball.
Colour rayColour(const SceneSolids& solids, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  double best = kInf;
  Colour col = kBackground;
  if (d.z() < 0.0) {
    best = -o.z() / d.z();
    const Eigen::Vector3d g = o + best * d;
    col = groundColour(solids, g.head<2>());
  }
  for (const Cylinder& c : solids.cylinders) {
    const double t = hitCylinder(o, d, c.p0, c.axis, c.len, c.r);
    if (t < best) {
      best = t;
      const Eigen::Vector3d w = o + t * d - c.p0;
      const Eigen::Vector3d n = (w - w.dot(c.axis) * c.axis).normalized();
      col = scale(kWhite, 0.85 + 0.15 * std::max(0.0, n.dot(kLight)));
    }
  }
  if (solids.scene.ballR) {
    const double r = solids.scene.ballRadiusM;
    const double t = hitSphere(o, d, solids.ballC, r);
    if (t < best) {
      const Eigen::Vector3d n = (o + t * d - solids.ballC) / r;
      col = scale(kRed, 0.45 + 0.55 * std::max(0.0, n.dot(kLight)));
    }
  }
  return col;
}

}  // namespace

RenderedFrame SceneRenderer::render(const Scene& scene, const RenderOptions& options) const {
  const Intrinsics& k = view_.calibration.intrinsics;
  const Eigen::Matrix3d rot = view_.cameraInRobot.linear() * openCvFromCameraRotation().transpose();
  const Eigen::Vector3d o = view_.cameraInRobot.translation();
  const SceneSolids solids(scene);
  RenderedFrame frame;
  frame.bgr.create(k.height, k.width, CV_8UC3);
  for (int v = 0; v < k.height; ++v) {
    cv::Vec3b* out = frame.bgr.ptr<cv::Vec3b>(v);
    for (int u = 0; u < k.width; ++u) {
      const Eigen::Vector3d d = rot * raysCv_[static_cast<std::size_t>(v) * k.width + u];
      const Colour col = rayColour(solids, o, d);
      out[u] =
          cv::Vec3b(cv::saturate_cast<std::uint8_t>(col.b), cv::saturate_cast<std::uint8_t>(col.g),
                    cv::saturate_cast<std::uint8_t>(col.r));
    }
  }
  frame.yuyv = bgrToYuyv(frame.bgr, options.noiseSigma, options.seed);
  frame.truth = truth(scene);
  return frame;
}

}  // namespace naokick::vision

#include "naokick/vision_offline/checkerboard_calibration.hpp"

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <numbers>
#include <numeric>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <stdexcept>

namespace naokick::vision {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kMaxTiltDeg = 40.0;       // about each of the board's x and y axes
constexpr double kMaxRollDeg = 15.0;       // about the board's normal
constexpr double kMaxViewAngleDeg = 60.0;  // board normal to the line of sight to its centre
// A view is an outlier if its reprojection RMS exceeds both of these.
constexpr double kOutlierViewMinPx = 0.5;
constexpr double kOutlierViewFactor = 5.0;  // × the median view's RMS

cv::Matx33d cameraMatrix(const Intrinsics& k) {
  return {k.fx, 0.0, k.cx, 0.0, k.fy, k.cy, 0.0, 0.0, 1.0};
}

cv::Matx<double, 1, 5> distortionVector(const Distortion& d) {
  return {d.k1, d.k2, d.p1, d.p2, d.k3};
}

/// Undistorted normalised coordinates of many pixels (cv::undistortPoints, iterated to
/// convergence as projection.cpp does).
std::vector<cv::Point2d> undistortAll(const CameraCalibration& cal,
                                      const std::vector<cv::Point2d>& pixels) {
  std::vector<cv::Point2d> out;
  cv::undistortPoints(
      pixels, out, cameraMatrix(cal.intrinsics), distortionVector(cal.distortion), cv::noArray(),
      cv::noArray(), cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-12));
  return out;
}

void checkSpec(const CheckerboardSpec& spec) {
  if (spec.innerCols < 2 || spec.innerRows < 2)
    throw std::invalid_argument("CheckerboardSpec: needs at least 2 × 2 inner corners");
  if (!(spec.squareM > 0.0) || !(spec.marginM >= 0.0))
    throw std::invalid_argument("CheckerboardSpec: square size must be > 0 and margin >= 0");
}

/// A uniform double in [a, b) from the generator's top 53 bits (the same on every platform,
/// unlike std::uniform_real_distribution).
double uniform(std::mt19937_64& rng, double a, double b) {
  return a + (b - a) * static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
}

/// Points on the outline of the board (margin included) in the board frame.
std::vector<Eigen::Vector3d> boardOutline(const CheckerboardSpec& spec, int perEdge = 16) {
  const double s = spec.squareM;
  const double x0 = -s - spec.marginM;
  const double y0 = -s - spec.marginM;
  const double x1 = spec.innerCols * s + spec.marginM;
  const double y1 = spec.innerRows * s + spec.marginM;
  std::vector<Eigen::Vector3d> out;
  out.reserve(static_cast<std::size_t>(4 * perEdge));
  for (int i = 0; i < perEdge; ++i) {
    const double f = static_cast<double>(i) / perEdge;
    out.emplace_back(x0 + f * (x1 - x0), y0, 0.0);
    out.emplace_back(x1, y0 + f * (y1 - y0), 0.0);
    out.emplace_back(x1 - f * (x1 - x0), y1, 0.0);
    out.emplace_back(x0, y1 - f * (y1 - y0), 0.0);
  }
  return out;
}

/// `n` sub-pixel offsets in (−0.5, 0.5)² on a rank-1 lattice, x_k = (k + ½)/n − ½,
/// y_k = ((g·k mod n) + ½)/n − ½, with the generator g that spreads them most evenly (largest
/// smallest distance on the torus). Every sample has a column and a row of its own, so an edge
/// along an image axis is resolved to 1/n px rather than the 1/√n of a square grid.
std::vector<Eigen::Vector2d> latticeOffsets(int n) {
  int bestG = 1;
  double best = -1.0;
  for (int g = 1; g < n; ++g) {
    if (std::gcd(g, n) != 1) continue;
    double minDist = 1e9;
    for (int k = 1; k < n; ++k) {
      const double dx = static_cast<double>(k) / n;
      const double dy = static_cast<double>((g * k) % n) / n;
      minDist = std::min(minDist, std::hypot(std::min(dx, 1.0 - dx), std::min(dy, 1.0 - dy)));
    }
    if (minDist > best + 1e-12) {
      best = minDist;
      bestG = g;
    }
  }
  std::vector<Eigen::Vector2d> out;
  out.reserve(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k)
    out.emplace_back((k + 0.5) / n - 0.5, ((bestG * k) % n + 0.5) / n - 0.5);
  return out;
}

CameraCalibration nominalNaoPinhole() {
  CameraCalibration cal;
  cal.intrinsics.width = 640;
  cal.intrinsics.height = 480;
  cal.intrinsics.fx = focalFromFov(56.3 * kDeg, 640);
  cal.intrinsics.fy = focalFromFov(43.7 * kDeg, 480);
  cal.intrinsics.cx = 319.5;
  cal.intrinsics.cy = 239.5;
  return cal;
}

}  // namespace

std::vector<cv::Point3f> checkerboardObjectPoints(const CheckerboardSpec& spec) {
  checkSpec(spec);
  std::vector<cv::Point3f> pts;
  pts.reserve(static_cast<std::size_t>(spec.innerCols) * spec.innerRows);
  for (int j = 0; j < spec.innerRows; ++j)
    for (int i = 0; i < spec.innerCols; ++i)
      pts.emplace_back(static_cast<float>(i * spec.squareM), static_cast<float>(j * spec.squareM),
                       0.0f);
  return pts;
}

CheckerboardRenderer::CheckerboardRenderer(const CameraCalibration& cal) : cal_(cal) {
  const Intrinsics& k = cal_.intrinsics;
  if (k.width < 2 || k.height < 2 || !(k.fx > 0.0) || !(k.fy > 0.0))
    throw std::invalid_argument("CheckerboardRenderer: bad intrinsics");
  gridW_ = k.width + 2;
  const int gridH = k.height + 2;
  std::vector<cv::Point2d> grid;
  grid.reserve(static_cast<std::size_t>(gridW_) * gridH);
  for (int v = -1; v <= k.height; ++v)
    for (int u = -1; u <= k.width; ++u) grid.emplace_back(u, v);
  const std::vector<cv::Point2d> und = undistortAll(cal_, grid);
  normalized_.resize(und.size());
  for (std::size_t i = 0; i < und.size(); ++i) normalized_[i] = {und[i].x, und[i].y};
}

namespace {

/// The board plane seen along each grid ray: h[g] = M⁻¹ (x, y, 1) for the ray (x, y, 1) of grid
/// pixel g, with M = [r1 r2 t], so that h / h.z is the board point (bx, by, 1). Being linear in
/// (x, y), h interpolates bilinearly exactly as the rays do.
struct BoardRays {
  std::vector<Eigen::Vector3d> h;
  std::size_t gridW;  // the grid's pixels per row (u = −1 … width)
};

/// The class of the board point h / h.z: 0 background, 1 white (square or margin), 2 black.
class BoardShade {
 public:
  explicit BoardShade(const CheckerboardSpec& spec)
      : s_(spec.squareM),
        inv_(1.0 / s_),
        sqX1_(spec.innerCols * s_),
        sqY1_(spec.innerRows * s_),
        bx0_(-s_ - spec.marginM),
        bx1_(sqX1_ + spec.marginM),
        by0_(-s_ - spec.marginM),
        by1_(sqY1_ + spec.marginM) {}

  int operator()(const Eigen::Vector3d& hv) const {
    if (hv.z() <= 0.0) return 0;  // the ray meets the plane behind the camera
    const double bx = hv.x() / hv.z();
    const double by = hv.y() / hv.z();
    if (bx < bx0_ || bx >= bx1_ || by < by0_ || by >= by1_) return 0;
    if (bx < -s_ || bx >= sqX1_ || by < -s_ || by >= sqY1_) return 1;  // the margin
    const auto i = static_cast<std::int64_t>(std::floor(bx * inv_));
    const auto j = static_cast<std::int64_t>(std::floor(by * inv_));
    return ((i + j) & 1) == 0 ? 2 : 1;
  }

 private:
  double s_, inv_, sqX1_, sqY1_, bx0_, bx1_, by0_, by1_;
};

/// A sub-pixel ray: the grid cell to interpolate in and its bilinear weights.
struct RaySample {
  int du, dv;     // the cell's top-left grid pixel relative to the pixel (−1 or 0)
  double wu, wv;  // weights of the cell's right and bottom neighbours
};

std::vector<RaySample> raySamples(int supersample) {
  std::vector<RaySample> samples;
  for (const Eigen::Vector2d& off : latticeOffsets(supersample * supersample))
    samples.push_back({off.x() < 0.0 ? -1 : 0, off.y() < 0.0 ? -1 : 0,
                       off.x() < 0.0 ? 1.0 + off.x() : off.x(),
                       off.y() < 0.0 ? 1.0 + off.y() : off.y()});
  return samples;
}

/// The class at every pixel corner (u − ½, v − ½), u in [0, width], v in [0, height], row by row.
std::vector<std::uint8_t> cornerClasses(const BoardRays& rays, const BoardShade& shade,
                                        const Intrinsics& k) {
  const std::vector<Eigen::Vector3d>& h = rays.h;
  const std::size_t gw = rays.gridW;
  const std::size_t cw = static_cast<std::size_t>(k.width) + 1;
  std::vector<std::uint8_t> corner(cw * (static_cast<std::size_t>(k.height) + 1));
  for (std::size_t row = 0; row <= static_cast<std::size_t>(k.height); ++row)
    for (std::size_t col = 0; col < cw; ++col) {
      const std::size_t g = row * gw + col;
      corner[row * cw + col] =
          static_cast<std::uint8_t>(shade(0.25 * (h[g] + h[g + 1] + h[g + gw] + h[g + gw + 1])));
    }
  return corner;
}

/// The mean grey of pixel (u, v) over the sub-pixel rays.
float supersampledGrey(const BoardRays& rays, const BoardShade& shade,
                       const std::array<double, 3>& grey, const std::vector<RaySample>& samples,
                       int u, int v) {
  const std::vector<Eigen::Vector3d>& h = rays.h;
  const std::size_t gw = rays.gridW;
  double sum = 0.0;
  for (const RaySample& sm : samples) {
    const std::size_t i00 =
        static_cast<std::size_t>(v + 1 + sm.dv) * gw + static_cast<std::size_t>(u + 1 + sm.du);
    const Eigen::Vector3d top = (1.0 - sm.wu) * h[i00] + sm.wu * h[i00 + 1];
    const Eigen::Vector3d bot = (1.0 - sm.wu) * h[i00 + gw] + sm.wu * h[i00 + gw + 1];
    sum += grey[shade((1.0 - sm.wv) * top + sm.wv * bot)];
  }
  const double norm = 1.0 / static_cast<double>(samples.size());
  return static_cast<float>(sum * norm);
}

/// Draws the board into `acc`. A pixel whose four corners and centre agree is that class
/// throughout (squares and margin are many pixels wide); only the others are supersampled.
void drawBoard(cv::Mat& acc, const BoardRays& rays, const CheckerboardSpec& spec,
               const CheckerboardRenderOptions& opt, const Intrinsics& k) {
  const BoardShade shade(spec);
  const std::array<double, 3> grey{opt.background, opt.white, opt.black};
  const std::vector<RaySample> samples = raySamples(opt.supersample);
  const std::vector<std::uint8_t> corner = cornerClasses(rays, shade, k);
  const std::size_t cw = static_cast<std::size_t>(k.width) + 1;
  cv::parallel_for_(cv::Range(0, k.height), [&](const cv::Range& rows) {
    for (int v = rows.start; v < rows.end; ++v) {
      float* out = acc.ptr<float>(v);
      const std::uint8_t* c0 = corner.data() + static_cast<std::size_t>(v) * cw;
      const std::uint8_t* c1 = c0 + cw;
      for (int u = 0; u < k.width; ++u) {
        const int centre = shade(rays.h[static_cast<std::size_t>(v + 1) * rays.gridW + u + 1]);
        if (c0[u] == centre && c0[u + 1] == centre && c1[u] == centre && c1[u + 1] == centre) {
          out[u] = static_cast<float>(grey[centre]);
        } else {
          out[u] = supersampledGrey(rays, shade, grey, samples, u, v);
        }
      }
    }
  });
}

void blurAndAddNoise(cv::Mat& acc, const CheckerboardRenderOptions& opt) {
  if (opt.blurSigma > 0.0)
    cv::GaussianBlur(acc, acc, cv::Size(0, 0), opt.blurSigma, opt.blurSigma, cv::BORDER_REPLICATE);
  if (opt.noiseSigma > 0.0) {
    cv::Mat noise(acc.rows, acc.cols, CV_32FC1);
    cv::RNG rng(opt.seed);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, opt.noiseSigma);
    acc += noise;
  }
}

}  // namespace

cv::Mat CheckerboardRenderer::render(const Eigen::Isometry3d& boardInOpenCvCamera,
                                     const CheckerboardSpec& spec,
                                     const CheckerboardRenderOptions& opt) const {
  checkSpec(spec);
  if (opt.supersample < 1 || opt.supersample > 16)
    throw std::invalid_argument("CheckerboardRenderOptions: supersample must be in 1…16");
  const Intrinsics& k = cal_.intrinsics;
  cv::Mat acc(k.height, k.width, CV_32FC1, cv::Scalar(opt.background));
  Eigen::Matrix3d m;  // M = [r1 r2 t]: BoardRays' homography
  m.col(0) = boardInOpenCvCamera.linear().col(0);
  m.col(1) = boardInOpenCvCamera.linear().col(1);
  m.col(2) = boardInOpenCvCamera.translation();
  if (std::abs(m.determinant()) >= 1e-12) {
    const Eigen::Matrix3d mInv = m.inverse();
    BoardRays rays{std::vector<Eigen::Vector3d>(normalized_.size()),
                   static_cast<std::size_t>(gridW_)};
    for (std::size_t i = 0; i < rays.h.size(); ++i)
      rays.h[i] = mInv * Eigen::Vector3d(normalized_[i].x(), normalized_[i].y(), 1.0);
    drawBoard(acc, rays, spec, opt, k);
  }
  blurAndAddNoise(acc, opt);
  cv::Mat img;
  acc.convertTo(img, CV_8UC1);  // rounds to nearest and saturates
  return img;
}

cv::Mat renderCheckerboard(const CameraCalibration& cal,
                           const Eigen::Isometry3d& boardInOpenCvCamera,
                           const CheckerboardSpec& spec, const CheckerboardRenderOptions& opt) {
  return CheckerboardRenderer(cal).render(boardInOpenCvCamera, spec, opt);
}

namespace {

/// Where a board pose must put the board: its outline inside the image, kInside px from the
/// edges, and within the normalised radius rMax of the distortion's real image points.
struct PoseBounds {
  const CameraCalibration& cal;
  std::vector<Eigen::Vector3d> outline;  // in the board frame
  Eigen::Vector3d centre;                // of the inner corners, in the board frame
  double uLo, uHi, vLo, vHi;
  double rMax;
};

PoseBounds poseBounds(const CameraCalibration& cal, const CheckerboardSpec& spec) {
  const Intrinsics& k = cal.intrinsics;
  constexpr double kInside = 2.0;  // px the board must stay inside the image
  // The largest normalised radius inside the image: a projected point beyond it can only be a
  // fold of the distortion polynomial, never a real image point.
  double rMax = 0.0;
  for (const cv::Point2d& p : undistortAll(cal, {{0.0, 0.0},
                                                 {k.width - 1.0, 0.0},
                                                 {0.0, k.height - 1.0},
                                                 {k.width - 1.0, k.height - 1.0}}))
    rMax = std::max(rMax, std::hypot(p.x, p.y));
  return {cal,
          boardOutline(spec),
          Eigen::Vector3d((spec.innerCols - 1) * spec.squareM / 2.0,
                          (spec.innerRows - 1) * spec.squareM / 2.0, 0.0),
          kInside,
          k.width - 1.0 - kInside,
          kInside,
          k.height - 1.0 - kInside,
          rMax};
}

/// One random draw of a board pose: its depth and rotation, and where in its cell it goes.
struct PoseDraw {
  double depth, tiltX, tiltY, roll;  // m, rad
  double gapU, gapV;                 // px from the image edge, for a cell at an edge
  double offU, offV;                 // px from the image centre, for a middle cell
};

PoseDraw drawPose(std::mt19937_64& rng, const Intrinsics& k) {
  PoseDraw d{};
  d.depth = uniform(rng, 0.3, 0.8);
  d.tiltX = uniform(rng, -kMaxTiltDeg, kMaxTiltDeg) * kDeg;
  d.tiltY = uniform(rng, -kMaxTiltDeg, kMaxTiltDeg) * kDeg;
  d.roll = uniform(rng, -kMaxRollDeg, kMaxRollDeg) * kDeg;
  d.gapU = uniform(rng, 0.0, 12.0);
  d.gapV = uniform(rng, 0.0, 12.0);
  d.offU = uniform(rng, -0.1, 0.1) * k.width;
  d.offV = uniform(rng, -0.1, 0.1) * k.height;
  return d;
}

/// The board centre in the camera frame that puts the board's image box at the target of cell
/// (gx, gy) of the image's 3 × 3 (depth kept), or nothing if the board reaches behind the camera.
std::optional<Eigen::Vector3d> slideIntoCell(const PoseBounds& b, const Eigen::Matrix3d& rot,
                                             const PoseDraw& d, int gx, int gy) {
  const Intrinsics& k = b.cal.intrinsics;
  Eigen::Vector3d c(0.0, 0.0, d.depth);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = rot;
  for (int iter = 0; iter < 10; ++iter) {
    pose.translation() = c - rot * b.centre;
    double u0 = 1e9, u1 = -1e9, v0 = 1e9, v1 = -1e9;
    for (const Eigen::Vector3d& o : b.outline) {
      const Eigen::Vector3d p = pose * o;
      if (p.z() < 0.05) return std::nullopt;
      const std::optional<Pixel> q = projectOpenCvPoint(b.cal, p);
      u0 = std::min(u0, q->u);
      u1 = std::max(u1, q->u);
      v0 = std::min(v0, q->v);
      v1 = std::max(v1, q->v);
    }
    const double du = gx == 0   ? (b.uLo + d.gapU) - u0
                      : gx == 2 ? (b.uHi - d.gapU) - u1
                                : (k.width - 1.0) / 2.0 + d.offU - (u0 + u1) / 2.0;
    const double dv = gy == 0   ? (b.vLo + d.gapV) - v0
                      : gy == 2 ? (b.vHi - d.gapV) - v1
                                : (k.height - 1.0) / 2.0 + d.offV - (v0 + v1) / 2.0;
    c.x() += du * c.z() / k.fx;
    c.y() += dv * c.z() / k.fy;
  }
  return c;
}

/// Whether the board at `pose` (rotation rot, centre c) is seen at most kMaxViewAngleDeg off its
/// normal and its whole outline lands inside the bounds.
bool fitsInImage(const PoseBounds& b, const Eigen::Matrix3d& rot, const Eigen::Isometry3d& pose,
                 const Eigen::Vector3d& c) {
  if (!(std::acos(std::abs(rot.col(2).dot(c.normalized()))) <= kMaxViewAngleDeg * kDeg))
    return false;
  for (const Eigen::Vector3d& o : b.outline) {
    const Eigen::Vector3d p = pose * o;
    const std::optional<Pixel> q = p.z() >= 0.05 ? projectOpenCvPoint(b.cal, p) : std::nullopt;
    if (!q || q->u < b.uLo || q->u > b.uHi || q->v < b.vLo || q->v > b.vHi ||
        std::hypot(p.x() / p.z(), p.y() / p.z()) > b.rMax)
      return false;
  }
  return true;
}

}  // namespace

std::vector<Eigen::Isometry3d> calibrationPoses(int count, std::uint64_t seed,
                                                const CameraCalibration& cal,
                                                const CheckerboardSpec& spec) {
  checkSpec(spec);
  if (count < 0) throw std::invalid_argument("calibrationPoses: count must be >= 0");
  const PoseBounds bounds = poseBounds(cal, spec);
  // Corners of the image first, then its edges, then its centre.
  constexpr std::array<std::array<int, 2>, 9> kCells{
      {{0, 0}, {2, 0}, {2, 2}, {0, 2}, {1, 0}, {2, 1}, {1, 2}, {0, 1}, {1, 1}}};

  std::mt19937_64 rng(seed);
  std::vector<Eigen::Isometry3d> poses;
  poses.reserve(static_cast<std::size_t>(count));
  for (int n = 0; n < count; ++n) {
    const auto [gx, gy] = kCells[static_cast<std::size_t>(n) % kCells.size()];
    bool found = false;
    for (int attempt = 0; attempt < 10000 && !found; ++attempt) {
      const PoseDraw d = drawPose(rng, cal.intrinsics);
      const Eigen::Matrix3d rot = (Eigen::AngleAxisd(d.roll, Eigen::Vector3d::UnitZ()) *
                                   Eigen::AngleAxisd(d.tiltX, Eigen::Vector3d::UnitX()) *
                                   Eigen::AngleAxisd(d.tiltY, Eigen::Vector3d::UnitY()))
                                      .toRotationMatrix();
      const std::optional<Eigen::Vector3d> c = slideIntoCell(bounds, rot, d, gx, gy);
      if (!c) continue;
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      pose.linear() = rot;
      pose.translation() = *c - rot * bounds.centre;
      found = fitsInImage(bounds, rot, pose, *c);
      if (found) poses.push_back(pose);
    }
    if (!found) throw std::runtime_error("calibrationPoses: no board pose fits inside the image");
  }
  return poses;
}

std::vector<Eigen::Isometry3d> calibrationPoses(int count, std::uint64_t seed) {
  return calibrationPoses(count, seed, nominalNaoPinhole(), CheckerboardSpec{});
}

std::optional<std::vector<cv::Point2f>> findCheckerboardCorners(const cv::Mat& gray,
                                                                const CheckerboardSpec& spec) {
  checkSpec(spec);
  CV_Assert(gray.type() == CV_8UC1);
  std::vector<cv::Point2f> corners;
  const cv::Size pattern(spec.innerCols, spec.innerRows);
  if (!cv::findChessboardCorners(gray, pattern, corners,
                                 cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_FAST_CHECK))
    return std::nullopt;
  // A window that reaches no neighbouring corner: half the smallest corner spacing, minus one.
  double minDist = 1e9;
  for (int j = 0; j < spec.innerRows; ++j)
    for (int i = 0; i < spec.innerCols; ++i) {
      const cv::Point2f& p = corners[static_cast<std::size_t>(j * spec.innerCols + i)];
      if (i + 1 < spec.innerCols)
        minDist = std::min(
            minDist, cv::norm(corners[static_cast<std::size_t>(j * spec.innerCols + i + 1)] - p));
      if (j + 1 < spec.innerRows)
        minDist = std::min(
            minDist, cv::norm(corners[static_cast<std::size_t>((j + 1) * spec.innerCols + i)] - p));
    }
  const int half = std::clamp(static_cast<int>(std::floor(minDist / 2.0)) - 1, 2, 10);
  cv::cornerSubPix(gray, corners, cv::Size(half, half), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-6));
  return corners;
}

namespace {

/// The boards found in the rendered images: for each, its corners in the image and on the board.
struct BoardViews {
  std::vector<std::vector<cv::Point3f>> objectPoints;
  std::vector<std::vector<cv::Point2f>> imagePoints;
};

/// Renders the board at each pose and finds its corners, noting used and rejected images.
BoardViews findRenderedBoards(const CameraCalibration& trueCal,
                              const std::vector<Eigen::Isometry3d>& poses,
                              const CalibrationRunOptions& opt, CalibrationResult& result) {
  const CheckerboardRenderer renderer(trueCal);
  const std::vector<cv::Point3f> object = checkerboardObjectPoints(opt.board);
  BoardViews views;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    CheckerboardRenderOptions ro = opt.render;
    ro.seed = opt.seed * 1000 + i;
    const cv::Mat img = renderer.render(poses[i], opt.board, ro);
    if (std::optional<std::vector<cv::Point2f>> corners = findCheckerboardCorners(img, opt.board)) {
      result.usedImages.push_back(static_cast<int>(i));
      views.imagePoints.push_back(std::move(*corners));
      views.objectPoints.push_back(object);
    } else {
      result.rejectedImages.push_back(static_cast<int>(i));
    }
  }
  const int found = static_cast<int>(views.imagePoints.size());
  if (found < kMinCalibrationBoards)
    throw std::runtime_error("calibrateFromRenderedBoards: the checkerboard was found in only " +
                             std::to_string(found) + " of " + std::to_string(poses.size()) +
                             " rendered images; calibration needs at least " +
                             std::to_string(kMinCalibrationBoards));
  return views;
}

/// What cv::calibrateCamera returns: the reprojection RMS, camera matrix, distortion, the
/// intrinsics' standard deviations and each view's RMS.
struct CameraFit {
  double rmsPx = 0.0;
  cv::Mat camera, dist, stdIntrinsics, perView;
};

CameraFit fitCamera(const BoardViews& views, const Intrinsics& size, bool fixK3) {
  CameraFit fit;
  fit.camera = cv::Mat::eye(3, 3, CV_64F);
  fit.dist = cv::Mat::zeros(1, 5, CV_64F);
  std::vector<cv::Mat> rvecs, tvecs;
  cv::Mat stdExtrinsics;
  fit.rmsPx = cv::calibrateCamera(
      views.objectPoints, views.imagePoints, cv::Size(size.width, size.height), fit.camera,
      fit.dist, rvecs, tvecs, fit.stdIntrinsics, stdExtrinsics, fit.perView,
      fixK3 ? cv::CALIB_FIX_K3 : 0,
      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 200, DBL_EPSILON));
  return fit;
}

/// Drops the views whose reprojection RMS stands out (a board whose corners were found in the
/// wrong places, shifted by a row, say), as one would by hand; false if none does.
bool dropOutlierViews(const cv::Mat& perView, std::size_t imagesRendered, BoardViews& views,
                      CalibrationResult& result) {
  std::vector<double> errors(perView.begin<double>(), perView.end<double>());
  std::vector<double> sorted = errors;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double limit = std::max(kOutlierViewMinPx, kOutlierViewFactor * sorted[sorted.size() / 2]);
  if (std::none_of(errors.begin(), errors.end(), [&](double e) { return e > limit; })) return false;
  std::vector<int> kept;
  std::vector<std::vector<cv::Point2f>> keptImagePoints;
  for (std::size_t v = 0; v < errors.size(); ++v) {
    if (errors[v] > limit) {
      result.outlierImages.push_back(result.usedImages[v]);
    } else {
      kept.push_back(result.usedImages[v]);
      keptImagePoints.push_back(std::move(views.imagePoints[v]));
    }
  }
  if (static_cast<int>(kept.size()) < kMinCalibrationBoards)
    throw std::runtime_error(
        "calibrateFromRenderedBoards: only " + std::to_string(kept.size()) + " of " +
        std::to_string(imagesRendered) +
        " rendered images are left after dropping the outlier views; calibration needs at "
        "least " +
        std::to_string(kMinCalibrationBoards));
  result.usedImages = std::move(kept);
  views.imagePoints = std::move(keptImagePoints);
  views.objectPoints.resize(views.imagePoints.size());
  return true;
}

/// The fit's calibration, per-view RMS and each coefficient beside its truth into `result`.
void storeFit(const CameraFit& fit, const CameraCalibration& trueCal, CalibrationResult& result) {
  const Intrinsics& tk = trueCal.intrinsics;
  Intrinsics& ek = result.calibration.intrinsics;
  ek.width = tk.width;
  ek.height = tk.height;
  ek.fx = fit.camera.at<double>(0, 0);
  ek.fy = fit.camera.at<double>(1, 1);
  ek.cx = fit.camera.at<double>(0, 2);
  ek.cy = fit.camera.at<double>(1, 2);
  Distortion& ed = result.calibration.distortion;
  ed.k1 = fit.dist.at<double>(0);
  ed.k2 = fit.dist.at<double>(1);
  ed.p1 = fit.dist.at<double>(2);
  ed.p2 = fit.dist.at<double>(3);
  ed.k3 = fit.dist.at<double>(4);
  for (int i = 0; i < fit.perView.rows * fit.perView.cols; ++i)
    result.perViewRmsPx.push_back(fit.perView.at<double>(i));

  const Distortion& td = trueCal.distortion;
  const cv::Mat& sdv = fit.stdIntrinsics;
  const std::array<const char*, 9> names{"fx", "fy", "cx", "cy", "k1", "k2", "p1", "p2", "k3"};
  const std::array<double, 9> values{ek.fx, ek.fy, ek.cx, ek.cy, ed.k1, ed.k2, ed.p1, ed.p2, ed.k3};
  const std::array<double, 9> truths{tk.fx, tk.fy, tk.cx, tk.cy, td.k1, td.k2, td.p1, td.p2, td.k3};
  for (std::size_t i = 0; i < names.size(); ++i) {
    const double sd =
        static_cast<int>(i) < sdv.rows * sdv.cols ? sdv.at<double>(static_cast<int>(i)) : 0.0;
    result.coefficients.push_back({names[i], values[i], sd, truths[i]});
  }
}

}  // namespace

CalibrationResult calibrateFromRenderedBoards(const CameraCalibration& trueCal,
                                              const CalibrationRunOptions& opt) {
  const std::vector<Eigen::Isometry3d> poses =
      opt.poses.empty() ? calibrationPoses(opt.images, opt.seed, trueCal, opt.board) : opt.poses;
  CalibrationResult result;
  result.imagesRendered = static_cast<int>(poses.size());
  BoardViews views = findRenderedBoards(trueCal, poses, opt, result);
  CameraFit fit = fitCamera(views, trueCal.intrinsics, opt.fixK3);
  if (dropOutlierViews(fit.perView, poses.size(), views, result))
    fit = fitCamera(views, trueCal.intrinsics, opt.fixK3);
  result.rmsPx = fit.rmsPx;
  storeFit(fit, trueCal, result);
  return result;
}

UndistortionDifference compareUndistortion(const CameraCalibration& estimate,
                                           const CameraCalibration& reference, int step) {
  if (step < 1) throw std::invalid_argument("compareUndistortion: step must be >= 1");
  const Intrinsics& k = reference.intrinsics;
  std::vector<cv::Point2d> pixels;
  auto axis = [step](int n) {
    std::vector<int> out;
    for (int i = 0; i < n - 1; i += step) out.push_back(i);
    out.push_back(n - 1);
    return out;
  };
  for (int v : axis(k.height))
    for (int u : axis(k.width)) pixels.emplace_back(u, v);
  const std::vector<cv::Point2d> a = undistortAll(estimate, pixels);
  const std::vector<cv::Point2d> b = undistortAll(reference, pixels);
  UndistortionDifference d;
  double sum = 0.0, sum2 = 0.0;
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    const double e = k.fx * std::hypot(a[i].x - b[i].x, a[i].y - b[i].y);
    sum += e;
    sum2 += e * e;
    if (e > d.maxPx) {
      d.maxPx = e;
      d.worstPixel = {pixels[i].x, pixels[i].y};
    }
  }
  d.meanPx = sum / static_cast<double>(pixels.size());
  d.rmsPx = std::sqrt(sum2 / static_cast<double>(pixels.size()));
  return d;
}

}  // namespace naokick::vision

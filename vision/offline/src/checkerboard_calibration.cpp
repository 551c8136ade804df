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

cv::Mat CheckerboardRenderer::render(const Eigen::Isometry3d& boardInOpenCvCamera,
                                     const CheckerboardSpec& spec,
                                     const CheckerboardRenderOptions& opt) const {
  checkSpec(spec);
  if (opt.supersample < 1 || opt.supersample > 16)
    throw std::invalid_argument("CheckerboardRenderOptions: supersample must be in 1…16");
  const Intrinsics& k = cal_.intrinsics;
  cv::Mat acc(k.height, k.width, CV_32FC1, cv::Scalar(opt.background));

  // The board plane as a homography: a camera point on the board is M (bx, by, 1) with
  // M = [r1 r2 t], so M⁻¹ (x, y, 1) = (bx, by, 1) / z for the ray (x, y, 1). Being linear in
  // (x, y), h = M⁻¹ (x, y, 1) interpolates bilinearly exactly as the rays do.
  Eigen::Matrix3d m;
  m.col(0) = boardInOpenCvCamera.linear().col(0);
  m.col(1) = boardInOpenCvCamera.linear().col(1);
  m.col(2) = boardInOpenCvCamera.translation();
  if (std::abs(m.determinant()) >= 1e-12) {
    const Eigen::Matrix3d mInv = m.inverse();
    std::vector<Eigen::Vector3d> h(normalized_.size());
    for (std::size_t i = 0; i < h.size(); ++i)
      h[i] = mInv * Eigen::Vector3d(normalized_[i].x(), normalized_[i].y(), 1.0);

    const double s = spec.squareM;
    const double inv = 1.0 / s;
    const double sqX1 = spec.innerCols * s;
    const double sqY1 = spec.innerRows * s;
    const double bx0 = -s - spec.marginM, bx1 = sqX1 + spec.marginM;
    const double by0 = -s - spec.marginM, by1 = sqY1 + spec.marginM;
    // 0: background, 1: white (square or margin), 2: black square.
    auto shade = [&](const Eigen::Vector3d& hv) {
      if (hv.z() <= 0.0) return 0;  // the ray meets the plane behind the camera
      const double bx = hv.x() / hv.z();
      const double by = hv.y() / hv.z();
      if (bx < bx0 || bx >= bx1 || by < by0 || by >= by1) return 0;
      if (bx < -s || bx >= sqX1 || by < -s || by >= sqY1) return 1;  // the margin
      const auto i = static_cast<std::int64_t>(std::floor(bx * inv));
      const auto j = static_cast<std::int64_t>(std::floor(by * inv));
      return ((i + j) & 1) == 0 ? 2 : 1;
    };
    const std::array<double, 3> grey{opt.background, opt.white, opt.black};

    // The sub-pixel rays: for each, the grid cell to interpolate in and its bilinear weights.
    struct Sample {
      int du, dv;     // the cell's top-left grid pixel relative to the pixel (−1 or 0)
      double wu, wv;  // weights of the cell's right and bottom neighbours
    };
    std::vector<Sample> samples;
    for (const Eigen::Vector2d& off : latticeOffsets(opt.supersample * opt.supersample))
      samples.push_back({off.x() < 0.0 ? -1 : 0, off.y() < 0.0 ? -1 : 0,
                         off.x() < 0.0 ? 1.0 + off.x() : off.x(),
                         off.y() < 0.0 ? 1.0 + off.y() : off.y()});
    const double norm = 1.0 / static_cast<double>(samples.size());
    const std::size_t gw = static_cast<std::size_t>(gridW_);

    // The class at every pixel corner (u − ½, v − ½), u in [0, width], v in [0, height]: a pixel
    // whose four corners and centre agree is that class throughout (squares and margin are many
    // pixels wide), only the others are supersampled.
    const std::size_t cw = static_cast<std::size_t>(k.width) + 1;
    std::vector<std::uint8_t> corner(cw * (static_cast<std::size_t>(k.height) + 1));
    for (std::size_t row = 0; row <= static_cast<std::size_t>(k.height); ++row)
      for (std::size_t col = 0; col < cw; ++col) {
        const std::size_t g = row * gw + col;
        corner[row * cw + col] =
            static_cast<std::uint8_t>(shade(0.25 * (h[g] + h[g + 1] + h[g + gw] + h[g + gw + 1])));
      }

    cv::parallel_for_(cv::Range(0, k.height), [&](const cv::Range& rows) {
      for (int v = rows.start; v < rows.end; ++v) {
        float* out = acc.ptr<float>(v);
        const std::uint8_t* c0 = corner.data() + static_cast<std::size_t>(v) * cw;
        const std::uint8_t* c1 = c0 + cw;
        for (int u = 0; u < k.width; ++u) {
          const int centre = shade(h[static_cast<std::size_t>(v + 1) * gw + u + 1]);
          if (c0[u] == centre && c0[u + 1] == centre && c1[u] == centre && c1[u + 1] == centre) {
            out[u] = static_cast<float>(grey[centre]);
            continue;
          }
          double sum = 0.0;
          for (const Sample& sm : samples) {
            const std::size_t i00 = static_cast<std::size_t>(v + 1 + sm.dv) * gw +
                                    static_cast<std::size_t>(u + 1 + sm.du);
            const Eigen::Vector3d top = (1.0 - sm.wu) * h[i00] + sm.wu * h[i00 + 1];
            const Eigen::Vector3d bot = (1.0 - sm.wu) * h[i00 + gw] + sm.wu * h[i00 + gw + 1];
            sum += grey[shade((1.0 - sm.wv) * top + sm.wv * bot)];
          }
          out[u] = static_cast<float>(sum * norm);
        }
      }
    });
  }

  if (opt.blurSigma > 0.0)
    cv::GaussianBlur(acc, acc, cv::Size(0, 0), opt.blurSigma, opt.blurSigma, cv::BORDER_REPLICATE);
  if (opt.noiseSigma > 0.0) {
    cv::Mat noise(k.height, k.width, CV_32FC1);
    cv::RNG rng(opt.seed);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, opt.noiseSigma);
    acc += noise;
  }
  cv::Mat img;
  acc.convertTo(img, CV_8UC1);  // rounds to nearest and saturates
  return img;
}

cv::Mat renderCheckerboard(const CameraCalibration& cal,
                           const Eigen::Isometry3d& boardInOpenCvCamera,
                           const CheckerboardSpec& spec, const CheckerboardRenderOptions& opt) {
  return CheckerboardRenderer(cal).render(boardInOpenCvCamera, spec, opt);
}

std::vector<Eigen::Isometry3d> calibrationPoses(int count, std::uint64_t seed,
                                                const CameraCalibration& cal,
                                                const CheckerboardSpec& spec) {
  checkSpec(spec);
  if (count < 0) throw std::invalid_argument("calibrationPoses: count must be >= 0");
  const Intrinsics& k = cal.intrinsics;
  constexpr double kInside = 2.0;  // px the board must stay inside the image
  const double uLo = kInside, uHi = k.width - 1.0 - kInside;
  const double vLo = kInside, vHi = k.height - 1.0 - kInside;
  // The largest normalised radius inside the image: a projected point beyond it can only be a
  // fold of the distortion polynomial, never a real image point.
  double rMax = 0.0;
  for (const cv::Point2d& p : undistortAll(cal, {{0.0, 0.0},
                                                 {k.width - 1.0, 0.0},
                                                 {0.0, k.height - 1.0},
                                                 {k.width - 1.0, k.height - 1.0}}))
    rMax = std::max(rMax, std::hypot(p.x, p.y));

  const std::vector<Eigen::Vector3d> outline = boardOutline(spec);
  const Eigen::Vector3d centre((spec.innerCols - 1) * spec.squareM / 2.0,
                               (spec.innerRows - 1) * spec.squareM / 2.0, 0.0);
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
      const double depth = uniform(rng, 0.3, 0.8);
      const double tiltX = uniform(rng, -kMaxTiltDeg, kMaxTiltDeg) * kDeg;
      const double tiltY = uniform(rng, -kMaxTiltDeg, kMaxTiltDeg) * kDeg;
      const double roll = uniform(rng, -kMaxRollDeg, kMaxRollDeg) * kDeg;
      const double gapU = uniform(rng, 0.0, 12.0);
      const double gapV = uniform(rng, 0.0, 12.0);
      const double offU = uniform(rng, -0.1, 0.1) * k.width;
      const double offV = uniform(rng, -0.1, 0.1) * k.height;
      const Eigen::Matrix3d rot = (Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()) *
                                   Eigen::AngleAxisd(tiltX, Eigen::Vector3d::UnitX()) *
                                   Eigen::AngleAxisd(tiltY, Eigen::Vector3d::UnitY()))
                                      .toRotationMatrix();
      Eigen::Vector3d c(0.0, 0.0, depth);  // the board centre in the camera frame
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      pose.linear() = rot;
      // Slide the board sideways (depth kept) until its image box sits at the target.
      bool ok = true;
      for (int iter = 0; iter < 10 && ok; ++iter) {
        pose.translation() = c - rot * centre;
        double u0 = 1e9, u1 = -1e9, v0 = 1e9, v1 = -1e9;
        for (std::size_t i = 0; i < outline.size() && ok; ++i) {
          const Eigen::Vector3d p = pose * outline[i];
          if (p.z() < 0.05) {
            ok = false;
            break;
          }
          const std::optional<Pixel> q = projectOpenCvPoint(cal, p);
          u0 = std::min(u0, q->u);
          u1 = std::max(u1, q->u);
          v0 = std::min(v0, q->v);
          v1 = std::max(v1, q->v);
        }
        if (!ok) break;
        const double du = gx == 0   ? (uLo + gapU) - u0
                          : gx == 2 ? (uHi - gapU) - u1
                                    : (k.width - 1.0) / 2.0 + offU - (u0 + u1) / 2.0;
        const double dv = gy == 0   ? (vLo + gapV) - v0
                          : gy == 2 ? (vHi - gapV) - v1
                                    : (k.height - 1.0) / 2.0 + offV - (v0 + v1) / 2.0;
        c.x() += du * c.z() / k.fx;
        c.y() += dv * c.z() / k.fy;
      }
      if (!ok) continue;
      pose.translation() = c - rot * centre;
      found = std::acos(std::abs(rot.col(2).dot(c.normalized()))) <= kMaxViewAngleDeg * kDeg;
      for (const Eigen::Vector3d& b : outline) {
        const Eigen::Vector3d p = pose * b;
        const std::optional<Pixel> q = p.z() >= 0.05 ? projectOpenCvPoint(cal, p) : std::nullopt;
        if (!q || q->u < uLo || q->u > uHi || q->v < vLo || q->v > vHi ||
            std::hypot(p.x() / p.z(), p.y() / p.z()) > rMax) {
          found = false;
          break;
        }
      }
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

CalibrationResult calibrateFromRenderedBoards(const CameraCalibration& trueCal,
                                              const CalibrationRunOptions& opt) {
  const std::vector<Eigen::Isometry3d> poses =
      opt.poses.empty() ? calibrationPoses(opt.images, opt.seed, trueCal, opt.board) : opt.poses;
  const CheckerboardRenderer renderer(trueCal);
  const std::vector<cv::Point3f> object = checkerboardObjectPoints(opt.board);

  CalibrationResult result;
  result.imagesRendered = static_cast<int>(poses.size());
  std::vector<std::vector<cv::Point3f>> objectPoints;
  std::vector<std::vector<cv::Point2f>> imagePoints;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    CheckerboardRenderOptions ro = opt.render;
    ro.seed = opt.seed * 1000 + i;
    const cv::Mat img = renderer.render(poses[i], opt.board, ro);
    if (std::optional<std::vector<cv::Point2f>> corners = findCheckerboardCorners(img, opt.board)) {
      result.usedImages.push_back(static_cast<int>(i));
      imagePoints.push_back(std::move(*corners));
      objectPoints.push_back(object);
    } else {
      result.rejectedImages.push_back(static_cast<int>(i));
    }
  }
  const int found = static_cast<int>(imagePoints.size());
  if (found < kMinCalibrationBoards)
    throw std::runtime_error("calibrateFromRenderedBoards: the checkerboard was found in only " +
                             std::to_string(found) + " of " + std::to_string(poses.size()) +
                             " rendered images; calibration needs at least " +
                             std::to_string(kMinCalibrationBoards));

  const Intrinsics& tk = trueCal.intrinsics;
  cv::Mat camera, dist, stdIntrinsics, perView;
  auto calibrate = [&] {
    camera = cv::Mat::eye(3, 3, CV_64F);
    dist = cv::Mat::zeros(1, 5, CV_64F);
    std::vector<cv::Mat> rvecs, tvecs;
    cv::Mat stdExtrinsics;
    return cv::calibrateCamera(
        objectPoints, imagePoints, cv::Size(tk.width, tk.height), camera, dist, rvecs, tvecs,
        stdIntrinsics, stdExtrinsics, perView, opt.fixK3 ? cv::CALIB_FIX_K3 : 0,
        cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 200, DBL_EPSILON));
  };
  result.rmsPx = calibrate();
  // A board whose corners were found in the wrong places (shifted by a row, say) stands out by
  // its reprojection error: drop such views, as one would by hand, and calibrate again.
  std::vector<double> errors(perView.begin<double>(), perView.end<double>());
  std::vector<double> sorted = errors;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double limit = std::max(kOutlierViewMinPx, kOutlierViewFactor * sorted[sorted.size() / 2]);
  if (std::any_of(errors.begin(), errors.end(), [&](double e) { return e > limit; })) {
    std::vector<int> kept;
    std::vector<std::vector<cv::Point2f>> keptImagePoints;
    for (std::size_t v = 0; v < errors.size(); ++v) {
      if (errors[v] > limit) {
        result.outlierImages.push_back(result.usedImages[v]);
      } else {
        kept.push_back(result.usedImages[v]);
        keptImagePoints.push_back(std::move(imagePoints[v]));
      }
    }
    if (static_cast<int>(kept.size()) < kMinCalibrationBoards)
      throw std::runtime_error(
          "calibrateFromRenderedBoards: only " + std::to_string(kept.size()) + " of " +
          std::to_string(poses.size()) +
          " rendered images are left after dropping the outlier views; calibration needs at "
          "least " +
          std::to_string(kMinCalibrationBoards));
    result.usedImages = std::move(kept);
    imagePoints = std::move(keptImagePoints);
    objectPoints.resize(imagePoints.size());
    result.rmsPx = calibrate();
  }

  Intrinsics& ek = result.calibration.intrinsics;
  ek.width = tk.width;
  ek.height = tk.height;
  ek.fx = camera.at<double>(0, 0);
  ek.fy = camera.at<double>(1, 1);
  ek.cx = camera.at<double>(0, 2);
  ek.cy = camera.at<double>(1, 2);
  Distortion& ed = result.calibration.distortion;
  ed.k1 = dist.at<double>(0);
  ed.k2 = dist.at<double>(1);
  ed.p1 = dist.at<double>(2);
  ed.p2 = dist.at<double>(3);
  ed.k3 = dist.at<double>(4);
  for (int i = 0; i < perView.rows * perView.cols; ++i)
    result.perViewRmsPx.push_back(perView.at<double>(i));

  const Distortion& td = trueCal.distortion;
  const std::array<const char*, 9> names{"fx", "fy", "cx", "cy", "k1", "k2", "p1", "p2", "k3"};
  const std::array<double, 9> values{ek.fx, ek.fy, ek.cx, ek.cy, ed.k1, ed.k2, ed.p1, ed.p2, ed.k3};
  const std::array<double, 9> truths{tk.fx, tk.fy, tk.cx, tk.cy, td.k1, td.k2, td.p1, td.p2, td.k3};
  for (std::size_t i = 0; i < names.size(); ++i) {
    const double sd = static_cast<int>(i) < stdIntrinsics.rows * stdIntrinsics.cols
                          ? stdIntrinsics.at<double>(static_cast<int>(i))
                          : 0.0;
    result.coefficients.push_back({names[i], values[i], sd, truths[i]});
  }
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

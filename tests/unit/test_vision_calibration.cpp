// The calibrated-pinhole baseline: checkerboards ray-cast through the synthetic distorted camera
// (config/camera.yaml, bottom camera), their corners found by OpenCV where the true model puts
// them, and cv::calibrateCamera on 20 of them recovering the camera. The images are synthetic.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>

#include "naokick/vision/camera_model.hpp"
#include "naokick/vision/projection.hpp"
#include "naokick/vision_offline/checkerboard_calibration.hpp"

namespace nv = naokick::vision;

namespace {

const std::filesystem::path kConfigDir = NAOKICK_CONFIG_DIR;
constexpr double kDegToRad = std::numbers::pi / 180.0;

const nv::CameraCalibration& trueCamera() {
  static const nv::CameraCalibration cal = nv::loadCameraConfig(kConfigDir / "camera.yaml").bottom;
  return cal;
}

struct TimedResult {
  nv::CalibrationResult result;
  double seconds = 0.0;
};

TimedResult timedCalibration(const nv::CalibrationRunOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  TimedResult r{nv::calibrateFromRenderedBoards(trueCamera(), opt), 0.0};
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

/// The default run (k1, k2, p1, p2, k3) and the k3 = 0 run, each computed once.
const TimedResult& defaultRun() {
  static const TimedResult r = timedCalibration({});
  return r;
}
const TimedResult& fixedK3Run() {
  static const TimedResult r = [] {
    nv::CalibrationRunOptions opt;
    opt.fixK3 = true;
    return timedCalibration(opt);
  }();
  return r;
}

/// The estimated distortion applied with the true intrinsics: the distortion alone.
nv::CameraCalibration distortionOnly(const nv::CalibrationResult& r) {
  nv::CameraCalibration cal = trueCamera();
  cal.distortion = r.calibration.distortion;
  return cal;
}

void printResult(const char* title, const TimedResult& t) {
  const nv::CalibrationResult& r = t.result;
  std::printf("%s: %zu of %d boards used (%zu not found, %zu outliers), RMS %.4f px, %.2f s\n",
              title, r.usedImages.size(), r.imagesRendered, r.rejectedImages.size(),
              r.outlierImages.size(), r.rmsPx, t.seconds);
  for (const nv::CoefficientEstimate& c : r.coefficients)
    std::printf("  %-2s  estimate %12.6f  (sd %.6f)  truth %12.6f  error %+.6f\n", c.name.c_str(),
                c.value, c.stdDev, c.truth, c.value - c.truth);
  const nv::UndistortionDifference d = nv::compareUndistortion(r.calibration, trueCamera(), 4);
  const nv::UndistortionDifference dd = nv::compareUndistortion(distortionOnly(r), trueCamera(), 4);
  std::printf("  undistortion vs truth over every 4th px of the image, × fx:\n");
  std::printf("    estimated K and distortion: max %.4f px at (%.0f, %.0f), mean %.4f, rms %.4f\n",
              d.maxPx, d.worstPixel.u, d.worstPixel.v, d.meanPx, d.rmsPx);
  std::printf(
      "    estimated distortion, true K: max %.4f px at (%.0f, %.0f), mean %.4f, rms %.4f\n",
      dd.maxPx, dd.worstPixel.u, dd.worstPixel.v, dd.meanPx, dd.rmsPx);
}

}  // namespace

TEST(VisionCalibration, RendersAGreyImageWithTheBoard) {
  const nv::CameraCalibration& cal = trueCamera();
  nv::CheckerboardSpec spec;
  nv::CheckerboardRenderOptions opt;
  opt.noiseSigma = 0.0;
  // Behind the camera: nothing but background.
  Eigen::Isometry3d behind = Eigen::Isometry3d::Identity();
  behind.translation() = Eigen::Vector3d(0.0, 0.0, -0.5);
  const cv::Mat empty = nv::renderCheckerboard(cal, behind, spec, opt);
  ASSERT_EQ(empty.type(), CV_8UC1);
  ASSERT_EQ(empty.cols, 640);
  ASSERT_EQ(empty.rows, 480);
  double lo = 0.0, hi = 0.0;
  cv::minMaxLoc(empty, &lo, &hi);
  EXPECT_EQ(lo, 128.0);
  EXPECT_EQ(hi, 128.0);

  // Facing the camera 0.5 m away, inner corner (0, 0) on the optical axis: the pixel on the axis
  // is a corner (mean of two black and two white quarters); the pixels diagonally off it lie in
  // the black squares (-1, -1) and (0, 0), those beside it in white ones.
  Eigen::Isometry3d facing = Eigen::Isometry3d::Identity();
  facing.translation() = Eigen::Vector3d(0.0, 0.0, 0.5);
  nv::CameraCalibration centred = cal;
  centred.intrinsics.cx = 320.0;
  centred.intrinsics.cy = 240.0;
  const cv::Mat img = nv::renderCheckerboard(centred, facing, spec, opt);
  EXPECT_NEAR(img.at<std::uint8_t>(240, 320), 125.0, 1.0);
  EXPECT_EQ(img.at<std::uint8_t>(230, 310), 25);
  EXPECT_EQ(img.at<std::uint8_t>(250, 330), 25);
  EXPECT_EQ(img.at<std::uint8_t>(230, 330), 225);
  EXPECT_EQ(img.at<std::uint8_t>(250, 310), 225);
  EXPECT_EQ(img.at<std::uint8_t>(5, 5), 128);  // outside the board

  // Noise: seeded, about sigma grey levels.
  nv::CheckerboardRenderOptions noisy;
  noisy.noiseSigma = 1.0;
  noisy.seed = 7;
  const cv::Mat n1 = nv::renderCheckerboard(cal, behind, spec, noisy);
  const cv::Mat n2 = nv::renderCheckerboard(cal, behind, spec, noisy);
  EXPECT_EQ(cv::norm(n1, n2, cv::NORM_INF), 0.0);
  cv::Scalar mean, sd;
  cv::meanStdDev(n1, mean, sd);
  EXPECT_NEAR(mean[0], 128.0, 0.05);
  EXPECT_NEAR(sd[0], 1.0, 0.1);  // integer rounding adds 1/12 level²
}

TEST(VisionCalibration, PosesAreWhatAPersonWouldTake) {
  const nv::CameraCalibration& cal = trueCamera();
  const nv::CheckerboardSpec spec;
  const std::vector<Eigen::Isometry3d> poses = nv::calibrationPoses(20, 1, cal, spec);
  ASSERT_EQ(poses.size(), 20u);
  const Eigen::Vector3d centre((spec.innerCols - 1) * spec.squareM / 2.0,
                               (spec.innerRows - 1) * spec.squareM / 2.0, 0.0);
  const std::vector<cv::Point3f> object = nv::checkerboardObjectPoints(spec);
  const double s0 = -spec.squareM - spec.marginM;  // the board's outline, margin included
  const double x1 = spec.innerCols * spec.squareM + spec.marginM;
  const double y1 = spec.innerRows * spec.squareM + spec.marginM;
  double du = 1e9, dv = 1e9;  // nearest inner corner to the image's left/right, top/bottom edges
  std::array<double, 4> nearestCorner{};  // nearest inner corner to each image corner
  nearestCorner.fill(1e9);
  const std::array<nv::Pixel, 4> imageCorners{{{0, 0}, {639, 0}, {0, 479}, {639, 479}}};
  std::array<int, 9> boardsInCell{};  // boards with a corner in each cell of a 3 × 3 image grid
  for (const Eigen::Isometry3d& pose : poses) {
    const Eigen::Vector3d c = pose * centre;
    EXPECT_GE(c.z(), 0.3);
    EXPECT_LE(c.z(), 0.8);
    // Tilts of at most 40° about two axes: the normal within 57° of the optical axis, and within
    // 60° of the line of sight.
    const Eigen::Vector3d normal = pose.linear().col(2);
    EXPECT_GT(normal.z(), std::cos(57.0 * kDegToRad));
    EXPECT_GT(std::abs(normal.dot(c.normalized())), std::cos(60.0 * kDegToRad) - 1e-12);
    for (double f = 0.0; f <= 1.0; f += 0.05)
      for (const Eigen::Vector3d& b :
           {Eigen::Vector3d(s0 + f * (x1 - s0), s0, 0), Eigen::Vector3d(s0 + f * (x1 - s0), y1, 0),
            Eigen::Vector3d(s0, s0 + f * (y1 - s0), 0),
            Eigen::Vector3d(x1, s0 + f * (y1 - s0), 0)}) {
        const auto p = nv::projectOpenCvPoint(cal, pose * b);
        ASSERT_TRUE(p);
        EXPECT_GE(p->u, 2.0);
        EXPECT_LE(p->u, 637.0);
        EXPECT_GE(p->v, 2.0);
        EXPECT_LE(p->v, 477.0);
      }
    std::array<bool, 9> inCell{};
    for (const cv::Point3f& o : object) {
      const auto p = nv::projectOpenCvPoint(cal, pose * Eigen::Vector3d(o.x, o.y, o.z));
      ASSERT_TRUE(p);
      du = std::min({du, p->u, 639.0 - p->u});
      dv = std::min({dv, p->v, 479.0 - p->v});
      for (std::size_t i = 0; i < 4; ++i)
        nearestCorner[i] = std::min(nearestCorner[i],
                                    std::hypot(p->u - imageCorners[i].u, p->v - imageCorners[i].v));
      inCell[static_cast<std::size_t>(std::clamp(static_cast<int>(p->v / 160.0), 0, 2) * 3 +
                                      std::clamp(static_cast<int>(p->u / 213.34), 0, 2))] = true;
    }
    for (std::size_t i = 0; i < 9; ++i) boardsInCell[i] += inCell[i] ? 1 : 0;
  }
  std::printf(
      "inner corners reach %.1f px from the left/right, %.1f px from the top/bottom; "
      "nearest to the image corners: %.1f %.1f %.1f %.1f px; boards per 3 x 3 cell:",
      du, dv, nearestCorner[0], nearestCorner[1], nearestCorner[2], nearestCorner[3]);
  for (int n : boardsInCell) std::printf(" %d", n);
  std::printf("\n");
  EXPECT_LT(du, 50.0);
  EXPECT_LT(dv, 50.0);
  for (double d : nearestCorner) EXPECT_LT(d, 120.0);
  for (int n : boardsInCell) EXPECT_GE(n, 4);

  // Deterministic, and another seed gives other poses.
  const std::vector<Eigen::Isometry3d> again = nv::calibrationPoses(20, 1, cal, spec);
  const std::vector<Eigen::Isometry3d> other = nv::calibrationPoses(20, 2, cal, spec);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    EXPECT_TRUE(poses[i].isApprox(again[i], 0.0));
    EXPECT_FALSE(poses[i].isApprox(other[i], 1e-6));
  }
  EXPECT_EQ(nv::calibrationPoses(3, 5).size(), 3u);  // the nominal-pinhole overload
}

TEST(VisionCalibration, FoundCornersLieOnTheTrueProjection) {
  const nv::CameraCalibration& cal = trueCamera();
  const nv::CheckerboardSpec spec;
  const nv::CheckerboardRenderer renderer(cal);
  const std::vector<Eigen::Isometry3d> poses = nv::calibrationPoses(20, 1, cal, spec);
  const std::vector<cv::Point3f> object = nv::checkerboardObjectPoints(spec);
  double worst = 0.0, sum = 0.0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    nv::CheckerboardRenderOptions opt;
    opt.seed = 1000 + i;
    const cv::Mat img = renderer.render(poses[i], spec, opt);
    const auto corners = nv::findCheckerboardCorners(img, spec);
    ASSERT_TRUE(corners) << "board " << i;
    ASSERT_EQ(corners->size(), object.size());
    std::vector<nv::Pixel> truth;
    for (const cv::Point3f& o : object)
      truth.push_back(*nv::projectOpenCvPoint(cal, poses[i] * Eigen::Vector3d(o.x, o.y, o.z)));
    // findChessboardCorners may start from either end of this 180°-symmetric grid.
    auto error = [&](std::size_t k, bool reversed) {
      const nv::Pixel& t = truth[reversed ? truth.size() - 1 - k : k];
      return std::hypot((*corners)[k].x - t.u, (*corners)[k].y - t.v);
    };
    const bool reversed = error(0, true) < error(0, false);
    for (std::size_t k = 0; k < corners->size(); ++k) {
      const double e = error(k, reversed);
      worst = std::max(worst, e);
      sum += e;
      ++count;
    }
  }
  const double mean = sum / static_cast<double>(count);
  std::printf("corner error over %zu corners of 20 boards: mean %.4f px, max %.4f px\n", count,
              mean, worst);
  EXPECT_LT(mean, 0.1);
  EXPECT_LT(worst, 0.2);
}

TEST(VisionCalibration, RecoversTheCamera) {
  const TimedResult& t = defaultRun();
  const nv::CalibrationResult& r = t.result;
  printResult("k1 k2 p1 p2 k3", t);
  EXPECT_EQ(r.imagesRendered, 20);
  EXPECT_EQ(r.usedImages.size() + r.rejectedImages.size() + r.outlierImages.size(), 20u);
  EXPECT_GE(r.usedImages.size(), 18u);
  EXPECT_EQ(r.perViewRmsPx.size(), r.usedImages.size());
  EXPECT_LT(r.rmsPx, 0.2);
  const nv::Intrinsics& e = r.calibration.intrinsics;
  const nv::Intrinsics& k = trueCamera().intrinsics;
  EXPECT_EQ(e.width, 640);
  EXPECT_EQ(e.height, 480);
  EXPECT_NEAR(e.fx, k.fx, 0.5);
  EXPECT_NEAR(e.fy, k.fy, 0.5);
  EXPECT_NEAR(e.cx, k.cx, 0.5);
  EXPECT_NEAR(e.cy, k.cy, 0.5);
  // The distortion: undistorting every 4th pixel with the estimated coefficients vs the true
  // ones (both with the true K) differs by less than 0.2 px (× fx) anywhere in the image.
  EXPECT_LT(nv::compareUndistortion(distortionOnly(r), trueCamera(), 4).maxPx, 0.2);
  // The whole estimated model (K and distortion): the principal point's own uncertainty (sd about
  // 0.1-0.15 px from 20 boards) adds to it, so it is bounded less tightly; the spread over seeds
  // is in docs/calibration-baseline.md.
  const nv::UndistortionDifference d = nv::compareUndistortion(r.calibration, trueCamera(), 4);
  EXPECT_LT(d.meanPx, 0.2);
  EXPECT_LT(d.maxPx, 0.5);
  ASSERT_EQ(r.coefficients.size(), 9u);
  EXPECT_EQ(r.coefficients[4].name, "k1");
  EXPECT_EQ(r.coefficients[4].value, r.calibration.distortion.k1);
  EXPECT_EQ(r.coefficients[4].truth, trueCamera().distortion.k1);
  EXPECT_GT(r.coefficients[4].stdDev, 0.0);
  // Against the plain pinhole (the uncalibrated baseline) the calibration is far better.
  nv::CameraCalibration pinhole = trueCamera();
  pinhole.distortion = {};
  const nv::UndistortionDifference plain = nv::compareUndistortion(pinhole, trueCamera(), 4);
  std::printf("  the plain pinhole (no distortion) for comparison: max %.3f px, mean %.3f px\n",
              plain.maxPx, plain.meanPx);
  EXPECT_GT(plain.maxPx, 10.0 * d.maxPx);
  EXPECT_LT(t.seconds, 10.0);
}

TEST(VisionCalibration, RecoversTheCameraWithK3Fixed) {
  const TimedResult& t = fixedK3Run();
  const nv::CalibrationResult& r = t.result;
  printResult("k1 k2 p1 p2 (k3 = 0)", t);
  EXPECT_LT(r.rmsPx, 0.2);
  EXPECT_EQ(r.calibration.distortion.k3, 0.0);
  EXPECT_EQ(r.coefficients[8].stdDev, 0.0);
  const nv::Intrinsics& e = r.calibration.intrinsics;
  const nv::Intrinsics& k = trueCamera().intrinsics;
  EXPECT_NEAR(e.fx, k.fx, 0.5);
  EXPECT_NEAR(e.fy, k.fy, 0.5);
  EXPECT_NEAR(e.cx, k.cx, 0.5);
  EXPECT_NEAR(e.cy, k.cy, 0.5);
  EXPECT_NEAR(r.calibration.distortion.k1, trueCamera().distortion.k1, 0.01);
  EXPECT_NEAR(r.calibration.distortion.k2, trueCamera().distortion.k2, 0.02);
  EXPECT_LT(nv::compareUndistortion(distortionOnly(r), trueCamera(), 4).maxPx, 0.2);
  const nv::UndistortionDifference d = nv::compareUndistortion(r.calibration, trueCamera(), 4);
  EXPECT_LT(d.meanPx, 0.2);
  EXPECT_LT(d.maxPx, 0.5);
}

TEST(VisionCalibration, FewerThanFiveBoardsThrows) {
  nv::CalibrationRunOptions four;
  four.images = 4;
  try {
    nv::calibrateFromRenderedBoards(trueCamera(), four);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "calibrateFromRenderedBoards: the checkerboard was found in only 4 of 4 rendered "
              "images; calibration needs at least 5");
  }
  // Six boards, four of them out of view: two found, four rejected.
  nv::CalibrationRunOptions mostlyHidden;
  mostlyHidden.poses = nv::calibrationPoses(2, 3, trueCamera());
  Eigen::Isometry3d behind = Eigen::Isometry3d::Identity();
  behind.translation() = Eigen::Vector3d(0.0, 0.0, -0.5);
  Eigen::Isometry3d aside = Eigen::Isometry3d::Identity();
  aside.translation() = Eigen::Vector3d(2.0, 0.0, 0.5);
  mostlyHidden.poses.insert(mostlyHidden.poses.end(), {behind, aside, behind, aside});
  EXPECT_THROW(
      {
        try {
          nv::calibrateFromRenderedBoards(trueCamera(), mostlyHidden);
        } catch (const std::runtime_error& e) {
          EXPECT_NE(std::string(e.what()).find("found in only 2 of 6 rendered images"),
                    std::string::npos)
              << e.what();
          throw;
        }
      },
      std::runtime_error);
}

TEST(VisionCalibration, DeterministicForASeed) {
  nv::CalibrationRunOptions opt;
  opt.images = 10;
  opt.seed = 42;
  const nv::CalibrationResult a = nv::calibrateFromRenderedBoards(trueCamera(), opt);
  const nv::CalibrationResult b = nv::calibrateFromRenderedBoards(trueCamera(), opt);
  EXPECT_EQ(a.rmsPx, b.rmsPx);
  EXPECT_EQ(a.usedImages, b.usedImages);
  ASSERT_EQ(a.coefficients.size(), b.coefficients.size());
  for (std::size_t i = 0; i < a.coefficients.size(); ++i)
    EXPECT_EQ(a.coefficients[i].value, b.coefficients[i].value) << a.coefficients[i].name;
  // Another seed: other boards, another (slightly different) estimate.
  opt.seed = 43;
  const nv::CalibrationResult c = nv::calibrateFromRenderedBoards(trueCamera(), opt);
  EXPECT_NE(a.calibration.intrinsics.fx, c.calibration.intrinsics.fx);
}

TEST(VisionCalibration, DropsABoardFoundOneRowOff) {
  // With this finer board and seed, OpenCV 4.6's findChessboardCorners reports board 19 one row
  // of squares off (~13 px): its view RMS stands out, it is dropped and the camera recalibrated.
  nv::CalibrationRunOptions opt;
  opt.board.innerCols = 11;
  opt.board.innerRows = 8;
  opt.board.squareM = 0.02;
  opt.board.marginM = 0.01;
  opt.seed = 16;
  const nv::CalibrationResult r = nv::calibrateFromRenderedBoards(trueCamera(), opt);
  EXPECT_EQ(r.outlierImages, std::vector<int>{19});
  EXPECT_EQ(r.usedImages.size() + r.rejectedImages.size() + r.outlierImages.size(), 20u);
  EXPECT_EQ(std::find(r.usedImages.begin(), r.usedImages.end(), 19), r.usedImages.end());
  EXPECT_LT(r.rmsPx, 0.2);
  EXPECT_NEAR(r.calibration.intrinsics.fx, trueCamera().intrinsics.fx, 0.5);
  EXPECT_NEAR(r.calibration.intrinsics.cx, trueCamera().intrinsics.cx, 0.5);
}

// The spread of the baseline over 30 seeds (about 25 s; the figures of
// docs/calibration-baseline.md), held to the bounds that page states: the intrinsics within
// 0.5 px in every seed, the distortion alone below 0.2 px in most:
//   build/default/bin/vision_calibration_tests --gtest_filter='*OverThirtySeeds*'
TEST(VisionCalibration, OverThirtySeedsTheIntrinsicsAndTheDistortionStayInTheirBounds) {
  for (const bool fixK3 : {false, true}) {
    std::vector<double> fullMax, fullMean, distMax, principal, focal, rms, seconds;
    int belowFullMax = 0, belowDistMax = 0, outliers = 0, notFound = 0;
    constexpr int kSeeds = 30;
    for (int seed = 1; seed <= kSeeds; ++seed) {
      nv::CalibrationRunOptions opt;
      opt.seed = static_cast<std::uint64_t>(seed);
      opt.fixK3 = fixK3;
      const TimedResult t = timedCalibration(opt);
      const nv::CalibrationResult& r = t.result;
      const nv::UndistortionDifference d = nv::compareUndistortion(r.calibration, trueCamera(), 4);
      const nv::UndistortionDifference dd =
          nv::compareUndistortion(distortionOnly(r), trueCamera(), 4);
      const nv::Intrinsics& e = r.calibration.intrinsics;
      const nv::Intrinsics& k = trueCamera().intrinsics;
      fullMax.push_back(d.maxPx);
      fullMean.push_back(d.meanPx);
      distMax.push_back(dd.maxPx);
      principal.push_back(std::hypot(e.cx - k.cx, e.cy - k.cy));
      focal.push_back(std::max(std::abs(e.fx - k.fx), std::abs(e.fy - k.fy)));
      rms.push_back(r.rmsPx);
      seconds.push_back(t.seconds);
      belowFullMax += d.maxPx < 0.2 ? 1 : 0;
      belowDistMax += dd.maxPx < 0.2 ? 1 : 0;
      outliers += static_cast<int>(r.outlierImages.size());
      notFound += static_cast<int>(r.rejectedImages.size());
    }
    auto row = [](const char* name, std::vector<double> v) {
      std::sort(v.begin(), v.end());
      std::printf("  %-44s median %.3f  p90 %.3f  worst %.3f\n", name, v[v.size() / 2],
                  v[v.size() * 9 / 10 - 1], v.back());
    };
    std::printf("%d seeds, 20 boards each, %s:\n", kSeeds,
                fixK3 ? "k1 k2 p1 p2 (k3 = 0)" : "k1 k2 p1 p2 k3");
    row("RMS reprojection error (px)", rms);
    row("|fx - fx*|, |fy - fy*| larger (px)", focal);
    row("principal point error (px)", principal);
    row("ray difference, estimated K + dist: max (px)", fullMax);
    row("ray difference, estimated K + dist: mean (px)", fullMean);
    row("ray difference, estimated dist, true K: max", distMax);
    row("run time (s)", seconds);
    std::printf(
        "  whole-model max < 0.2 px in %d of %d seeds; distortion-only max < 0.2 px in %d; "
        "%d boards not found, %d outliers dropped in all\n",
        belowFullMax, kSeeds, belowDistMax, notFound, outliers);
    // The page's bounds, with room for another libopencv's rounding.
    EXPECT_LT(*std::max_element(focal.begin(), focal.end()), 0.5);
    EXPECT_LT(*std::max_element(principal.begin(), principal.end()), 0.5);
    EXPECT_LT(*std::max_element(distMax.begin(), distMax.end()), 0.35);
    EXPECT_GE(belowDistMax, fixK3 ? 28 : 25) << "distortion-only max < 0.2 px";
    EXPECT_LT(*std::max_element(rms.begin(), rms.end()), 0.05);
    EXPECT_LE(notFound, 10) << "of 600 boards";
  }
}

#pragma once
// The "calibrated pinhole" baseline of the DMS evaluation: a planar checkerboard ray-cast through
// the synthetic (distorted) camera, the board poses a person would take when calibrating, and
// OpenCV's calibrateCamera run on the rendered images. The result is the intrinsics and the
// distortion a team would get by calibrating its robot — here against a camera whose model is
// known exactly. For tools and tests, not for the robot binary (allocates, takes seconds).

#include <Eigen/Geometry>
#include <cstdint>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "naokick/vision/camera_model.hpp"
#include "naokick/vision/projection.hpp"

namespace naokick::vision {

/// A planar checkerboard. Board frame: z = 0 is the board's face, inner corner (i, j) (column i
/// in [0, innerCols), row j in [0, innerRows)) is at (i·s, j·s, 0); the (innerCols + 1) ×
/// (innerRows + 1) squares start with a black one at (−s, −s); a white margin surrounds them.
struct CheckerboardSpec {
  int innerCols = 9;        // inner corners per row (OpenCV's patternSize.width)
  int innerRows = 6;        // inner corners per column (patternSize.height)
  double squareM = 0.025;   // square side, m (250 × 175 mm of squares: an A4 print)
  double marginM = 0.0125;  // white border outside the outer squares, m
};

struct CheckerboardRenderOptions {
  int supersample = 8;      // supersample² sub-pixel rays per pixel on an edge (1…16)
  double blurSigma = 1.0;   // the optics: Gaussian blur (px) before the noise; 0 = none
  double noiseSigma = 1.0;  // Gaussian noise on every pixel (grey levels); 0 = none
  std::uint64_t seed = 1;   // noise seed
  double black = 25.0;      // grey levels of the squares, the margin and what is not the board
  double white = 225.0;
  double background = 128.0;
};

/// The inner corners in the board frame (m), in the order cv::findChessboardCorners reports
/// them: row by row, (0, 0), (1, 0), …, (innerCols − 1, innerRows − 1).
std::vector<cv::Point3f> checkerboardObjectPoints(const CheckerboardSpec& spec);

/// Ray-casts checkerboards through one distorted camera. The undistorted viewing rays of the
/// pixel grid (one pixel beyond each image edge) are computed once, by cv::undistortPoints
/// iterated to convergence; sub-pixel rays are their bilinear interpolation (exact to ~1e-4 px:
/// the undistortion map is smooth at the pixel scale).
class CheckerboardRenderer {
 public:
  explicit CheckerboardRenderer(const CameraCalibration& cal);
  const CameraCalibration& calibration() const { return cal_; }

  /// See renderCheckerboard.
  cv::Mat render(const Eigen::Isometry3d& boardInOpenCvCamera, const CheckerboardSpec& spec,
                 const CheckerboardRenderOptions& opt = {}) const;

 private:
  CameraCalibration cal_;
  int gridW_ = 0;                            // width + 2: columns −1 … width
  std::vector<Eigen::Vector2d> normalized_;  // undistorted (x/z, y/z) per grid pixel
};

/// A grayscale CV_8UC1 image (the calibration's width × height, 640 × 480 for the NAO) of the
/// board at `boardInOpenCvCamera` (board frame → OpenCV camera frame: z forward, x right, y
/// down) seen through the distorted camera. Each pixel is the mean of supersample² sub-pixel
/// rays on a rank-1 lattice (each ray in its own sub-column and sub-row, so an edge along an
/// image axis is resolved to 1/supersample² px), intersected with the board plane and coloured
/// by square, margin or background; a pixel whose four corners and centre fall in the same
/// colour is filled without supersampling. Then a Gaussian blur of blurSigma (the optics) and
/// seeded Gaussian noise of noiseSigma grey levels. Pixel centres are at integer (u, v), as in
/// OpenCV.
/// Builds a CheckerboardRenderer each call; use one directly to render many boards.
cv::Mat renderCheckerboard(const CameraCalibration& cal,
                           const Eigen::Isometry3d& boardInOpenCvCamera,
                           const CheckerboardSpec& spec, const CheckerboardRenderOptions& opt);

/// `count` board poses (board frame in the OpenCV camera frame) a person would take when
/// calibrating: the board's centre 0.3–0.8 m in front, tilted up to ±40° about its x and y axes,
/// rolled up to ±15°, and slid sideways (depth kept) until its image touches, in turn, the
/// image's corners, edges and centre (a 3 × 3 grid of targets, corners first, 0–12 px from the
/// edges) so that the corners cover the whole image. A pose is kept only if the whole board,
/// margin included, projects through `cal` at least 2 px inside the image and its normal is
/// within 60° of the line of sight (steeper boards are not found by cv::findChessboardCorners);
/// otherwise it is redrawn. Deterministic for a seed (std::mt19937_64).
std::vector<Eigen::Isometry3d> calibrationPoses(int count, std::uint64_t seed,
                                                const CameraCalibration& cal,
                                                const CheckerboardSpec& spec = {});
/// As above for the NAO's nominal 640 × 480 pinhole (intrinsics from its 56.3° × 43.7° field of
/// view, no distortion) and the default board. Under barrel distortion these boards stay inside
/// the image too; for another camera pass its calibration.
std::vector<Eigen::Isometry3d> calibrationPoses(int count, std::uint64_t seed);

/// The inner corners of `spec` found in a grayscale image: cv::findChessboardCorners
/// (CALIB_CB_ADAPTIVE_THRESH | CALIB_CB_FAST_CHECK), then cv::cornerSubPix with the largest
/// window (half-size 2…10 px) that reaches no neighbouring corner. nullopt if not found.
std::optional<std::vector<cv::Point2f>> findCheckerboardCorners(const cv::Mat& gray,
                                                                const CheckerboardSpec& spec);

/// The minimum number of boards calibrateFromRenderedBoards accepts.
inline constexpr int kMinCalibrationBoards = 5;

struct CalibrationRunOptions {
  int images = 20;         // boards rendered (ignored when `poses` is given)
  std::uint64_t seed = 1;  // poses and the noise of image i (seed · 1000 + i)
  CheckerboardSpec board{};
  CheckerboardRenderOptions render{};  // render.seed is replaced per image
  bool fixK3 = false;  // false: k1, k2, p1, p2, k3 estimated; true: k3 fixed at 0 (CALIB_FIX_K3)
  /// Board poses to render instead of calibrationPoses(images, seed, trueCal, board).
  std::vector<Eigen::Isometry3d> poses;
};

/// One estimated parameter beside its true value.
struct CoefficientEstimate {
  std::string name;     // fx, fy, cx, cy, k1, k2, p1, p2, k3
  double value = 0.0;   // estimated
  double stdDev = 0.0;  // calibrateCamera's standard deviation (0 for a fixed coefficient)
  double truth = 0.0;   // of the camera that rendered the boards
};

struct CalibrationResult {
  CameraCalibration calibration;  // estimated: intrinsics and distortion
  double rmsPx = 0.0;             // calibrateCamera's RMS reprojection error over all corners
  int imagesRendered = 0;
  std::vector<int> usedImages;      // indices of the images calibrated on
  std::vector<int> rejectedImages;  // indices of the images whose board was not found
  /// Boards found but dropped after a first calibration, their view RMS above 0.5 px and 5 × the
  /// median view's (corners found in the wrong places); the calibration is then run again.
  std::vector<int> outlierImages;
  std::vector<double> perViewRmsPx;               // per used image, same order as usedImages
  std::vector<CoefficientEstimate> coefficients;  // fx, fy, cx, cy, k1, k2, p1, p2, k3
};

/// Renders the boards (calibrationPoses with opt.seed, noise seeded per image) through
/// `trueCal`, finds their corners (findCheckerboardCorners) and runs cv::calibrateCamera on them
/// (no initial guess; the model k1, k2, p1, p2, k3, or k3 fixed at 0; outlier views dropped, see
/// CalibrationResult). Deterministic for a seed. Throws std::runtime_error if fewer than
/// kMinCalibrationBoards boards are found (or left).
CalibrationResult calibrateFromRenderedBoards(const CameraCalibration& trueCal,
                                              const CalibrationRunOptions& opt = {});

/// How far apart two calibrations put the viewing rays of the same pixels: over the pixels
/// (u, v) = (0, step, 2·step, …, and the last column/row), both undistorted to normalised
/// coordinates, their difference scaled by `reference`'s fx (px equivalent).
struct UndistortionDifference {
  double maxPx = 0.0;
  double meanPx = 0.0;
  double rmsPx = 0.0;
  Pixel worstPixel;
};
UndistortionDifference compareUndistortion(const CameraCalibration& estimate,
                                           const CameraCalibration& reference, int step = 8);

}  // namespace naokick::vision

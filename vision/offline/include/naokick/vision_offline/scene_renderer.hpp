#pragma once
// A synthetic scene (field, lines, goal, poles, red ball) ray-cast through the distorted camera
// into a 640×480 YUYV 4:2:2 frame with seeded Gaussian sensor noise, with exact ground truth. For
// tools and tests, not for the robot binary. Not real-time safe (allocates the image).

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "naokick/vision/camera_model.hpp"
#include "naokick/vision/projection.hpp"
#include "naokick/vision/yuyv.hpp"

namespace naokick::vision {

inline constexpr double kBallRadiusM = 0.0325;

struct LineSegment {
  Eigen::Vector2d a;  // ground points in {R}, m
  Eigen::Vector2d b;
};

struct Goal {
  Eigen::Vector2d leftPostR;  // post axes on the ground in {R}, m
  Eigen::Vector2d rightPostR;
  double postRadiusM = 0.05;
  double heightM = 0.8;  // crossbar axis height
};

/// A lone white pole on the ground: a goal post without its goal, as a target marker.
struct Pole {
  Eigen::Vector2d baseR = Eigen::Vector2d::Zero();  // its axis on the ground in {R}, m
  double radiusM = 0.05;
  double heightM = 0.8;
};

struct Scene {
  std::vector<LineSegment> lines;
  double lineWidthM = 0.05;
  std::optional<Goal> goal;
  std::vector<Pole> poles;
  std::optional<Eigen::Vector2d> ballR;  // ball centre's ground point in {R}; centre z = radius
  double ballRadiusM = kBallRadiusM;
};

/// An SPL field (9 × 6 m, goal 1.5 m wide inside, penalty mark, goal and penalty areas, centre
/// circle) seen by a robot standing at (x, y) on the field (field frame: origin at the centre, x
/// towards the opponent goal) heading `headingRad`; the opponent goal in {R}.
Scene splScene(double robotFieldXM, double robotFieldYM, double robotHeadingRad,
               std::optional<Eigen::Vector2d> ballR);

struct RenderOptions {
  double noiseSigma = 2.0;  // Gaussian noise on Y, U and V (digital levels)
  std::uint64_t seed = 1;
};

struct GroundTruth {
  Eigen::Vector3d ballCentreR = Eigen::Vector3d::Zero();
  /// The ball centre projected through the distorted camera (if a ball is in front).
  std::optional<Pixel> ballCentrePx;
  /// The ball's whole silhouette is inside the image, unoccluded.
  bool ballFullyVisible = false;
  bool hasGoal = false;
  std::array<Eigen::Vector3d, 2> postBaseR{};        // [left, right]: post axis at z = 0
  std::array<std::optional<Pixel>, 2> postBasePx{};  // projected through the distorted camera
};

struct RenderedFrame {
  cv::Mat yuyv;  // CV_8UC2, Y0 U Y1 V
  cv::Mat bgr;   // CV_8UC3, the noise-free render before YUYV conversion
  GroundTruth truth;
};

class SceneRenderer {
 public:
  /// Undistorts the whole pixel grid once (cv::undistortPoints, iterated to convergence).
  explicit SceneRenderer(const CameraView& view);
  /// A new pose of the same camera; keeps the undistorted grid.
  void setCameraInRobot(const Eigen::Isometry3d& cameraInRobot);
  const CameraView& view() const { return view_; }

  RenderedFrame render(const Scene& scene, const RenderOptions& options = {}) const;
  /// Ground truth only (no image).
  GroundTruth truth(const Scene& scene) const;

 private:
  CameraView view_;
  std::vector<Eigen::Vector3d> raysCv_;  // per pixel, undistorted (x/z, y/z, 1) in OpenCV's frame
};

}  // namespace naokick::vision

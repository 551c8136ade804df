// The renderer puts the ball where the projection says, and the detector finds it there:
// 200 random fully visible placements in the bottom camera at the DMS pose (yaw 0, pitch 25°).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <random>

#include "naokick/model/robot.hpp"
#include "naokick/vision/ball_detector.hpp"
#include "naokick/vision_offline/scene_renderer.hpp"

namespace nv = naokick::vision;

namespace {

const std::filesystem::path kConfigDir = NAOKICK_CONFIG_DIR;

struct Fixture {
  naokick::model::Robot robot = naokick::model::loadRobot(kConfigDir);
  nv::CameraConfig cc = nv::loadCameraConfig(kConfigDir / "camera.yaml");
  nv::CameraView view = [this] {
    nv::CameraView v;
    v.calibration = cc.bottom;
    v.cameraInRobot =
        nv::cameraInRobot(robot.model, robot.standRad, nv::Camera::Bottom, 0.0, 0.4363);
    return v;
  }();
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

}  // namespace

TEST(VisionRenderer, YuyvRoundTripThroughOpenCv) {
  cv::Mat bgr(4, 8, CV_8UC3);
  for (int c = 0; c < 8; ++c)
    for (int r = 0; r < 4; ++r) bgr.at<cv::Vec3b>(r, c) = {static_cast<uchar>(30 * c), 140, 200};
  // Uniform pairs convert back to within rounding.
  cv::Mat pairs = bgr.clone();
  for (int c = 1; c < 8; c += 2)
    for (int r = 0; r < 4; ++r) pairs.at<cv::Vec3b>(r, c) = pairs.at<cv::Vec3b>(r, c - 1);
  cv::Mat back;
  cv::cvtColor(nv::bgrToYuyv(pairs), back, cv::COLOR_YUV2BGR_YUYV);
  for (int c = 0; c < 8; ++c)
    for (int r = 0; r < 4; ++r)
      for (int ch = 0; ch < 3; ++ch)
        EXPECT_NEAR(back.at<cv::Vec3b>(r, c)[ch], pairs.at<cv::Vec3b>(r, c)[ch], 3)
            << c << "," << ch;
}

TEST(VisionRenderer, GoalTruthAndRenderTime) {
  const Fixture& f = fixture();
  // The top camera, looking at the goal from the penalty mark.
  nv::CameraView top = f.view;
  top.calibration = f.cc.top;
  top.cameraInRobot = nv::cameraInRobot(f.robot.model, f.robot.standRad, nv::Camera::Top, 0.0, 0.0);
  const nv::SceneRenderer renderer(top);
  const nv::Scene scene = nv::splScene(2.5, 0.0, 0.0, Eigen::Vector2d(0.3, 0.0));
  const auto t0 = std::chrono::steady_clock::now();
  const nv::RenderedFrame frame = renderer.render(scene, {2.0, 3});
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::printf("render time (top camera, full SPL scene): %.1f ms\n", ms);
  EXPECT_LT(ms, 1000.0);
  EXPECT_EQ(frame.yuyv.type(), CV_8UC2);
  EXPECT_EQ(frame.yuyv.cols, 640);
  EXPECT_EQ(frame.yuyv.rows, 480);
  ASSERT_TRUE(frame.truth.hasGoal);
  EXPECT_NEAR(frame.truth.postBaseR[0].x(), 2.0, 1e-12);
  EXPECT_NEAR(frame.truth.postBaseR[0].y(), 0.8, 1e-12);
  EXPECT_NEAR(frame.truth.postBaseR[1].y(), -0.8, 1e-12);
  for (int i = 0; i < 2; ++i) {
    ASSERT_TRUE(frame.truth.postBasePx[i]);
    const nv::Pixel p = *frame.truth.postBasePx[i];
    ASSERT_GE(p.u, 2);
    ASSERT_LT(p.u, 638);
    ASSERT_GE(p.v, 2);
    ASSERT_LT(p.v, 478);
    // The render is white just above the base pixel (the post) and ...
    const cv::Vec3b above =
        frame.bgr.at<cv::Vec3b>(static_cast<int>(p.v) - 8, static_cast<int>(std::lround(p.u)));
    EXPECT_GT(std::min({above[0], above[1], above[2]}), 150);
  }
  EXPECT_TRUE(frame.truth.postBasePx[0]->u <
              frame.truth.postBasePx[1]->u);  // left post on the left
}

TEST(VisionBallDetector, FindsTheBallWhereTheProjectionSays) {
  const Fixture& f = fixture();
  const nv::SceneRenderer renderer(f.view);
  const nv::BallDetector detector(f.cc.ballDetector, f.view.calibration);
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> uu(0.0, 639.0), vv(0.0, 479.0);
  int placements = 0, hits = 0, found = 0;
  double sumErr = 0.0, maxErr = 0.0, renderMs = 0.0;
  while (placements < 200) {
    const auto g = nv::pixelToGroundUndistorted(f.view, {uu(rng), vv(rng)}, nv::kBallRadiusM);
    ASSERT_TRUE(g);
    const nv::Scene scene = nv::splScene(2.0, 0.5, 0.3, Eigen::Vector2d(g->x(), g->y()));
    if (!renderer.truth(scene).ballFullyVisible) continue;
    ++placements;
    const auto t0 = std::chrono::steady_clock::now();
    const nv::RenderedFrame frame =
        renderer.render(scene, {2.0, static_cast<std::uint64_t>(placements)});
    renderMs +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    ASSERT_TRUE(frame.truth.ballCentrePx);
    const nv::BallDetection det = detector.detect(frame.yuyv);
    if (!det.found) continue;
    ++found;
    const double err = std::hypot(det.centre.u - frame.truth.ballCentrePx->u,
                                  det.centre.v - frame.truth.ballCentrePx->v);
    sumErr += err;
    maxErr = std::max(maxErr, err);
    if (err <= 1.0) ++hits;
  }
  std::printf(
      "ball detector: %d/%d found, %d within 1 px; centre error mean %.3f px, max %.3f px; "
      "render %.1f ms/frame\n",
      found, placements, hits, found ? sumErr / found : 0.0, maxErr, renderMs / placements);
  EXPECT_GE(hits, 198);  // ≥ 99 %
}

TEST(VisionBallDetector, NoBallIsAnAnswer) {
  const Fixture& f = fixture();
  nv::SceneRenderer renderer(f.view);
  const nv::BallDetector detector(f.cc.ballDetector, f.view.calibration);
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> fx(-4.0, 4.0), fy(-2.8, 2.8), heading(-3.1, 3.1);
  for (int i = 0; i < 50; ++i) {
    const nv::Scene scene = nv::splScene(fx(rng), fy(rng), heading(rng), std::nullopt);
    const nv::RenderedFrame frame =
        renderer.render(scene, {3.0, static_cast<std::uint64_t>(i + 1000)});
    EXPECT_FALSE(frame.truth.ballCentrePx);
    EXPECT_FALSE(detector.detect(frame.yuyv).found) << i;
  }
}

// Goal-post bases in the top camera's render, against the renderer's ground truth.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "naokick/motion/motion_config.hpp"
#include "naokick/vision/goal_post_detector.hpp"
#include "naokick/vision/scene_renderer.hpp"

namespace nv = naokick::vision;

TEST(VisionGoalPosts, BasesNearTheTruth) {
  const std::filesystem::path dir = NAOKICK_CONFIG_DIR;
  const naokick::motion::MotionConfig mc = naokick::motion::loadMotionConfig(dir);
  nv::CameraView view;
  view.calibration = nv::loadCameraConfig(dir / "camera.yaml").top;
  view.cameraInRobot = nv::cameraInRobot(mc.model, mc.stand.postureRad, nv::Camera::Top, 0.0, 0.0);
  const nv::SceneRenderer renderer(view);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> fx(1.5, 2.7), fy(-0.5, 0.5), heading(-0.15, 0.15);
  int frames = 0, bothFound = 0;
  double maxDu = 0.0, maxDv = 0.0;
  for (int i = 0; i < 20; ++i) {
    const nv::Scene scene = nv::splScene(fx(rng), fy(rng), heading(rng), std::nullopt);
    const nv::RenderedFrame frame =
        renderer.render(scene, {2.0, static_cast<std::uint64_t>(i + 1)});
    bool visible = true;
    for (const auto& p : frame.truth.postBasePx)
      visible = visible && p && p->u > 30 && p->u < 610 && p->v > 10 && p->v < 470;
    if (!visible) continue;
    ++frames;
    const auto posts = nv::detectGoalPosts(frame.yuyv);
    if (posts.size() != 2) continue;
    ++bothFound;
    // Image left = {R} left: detections left to right are the left post, then the right.
    for (int k = 0; k < 2; ++k) {
      const nv::Pixel truth = *frame.truth.postBasePx[k];
      maxDu = std::max(maxDu, std::abs(posts[k].base.u - truth.u));
      maxDv = std::max(maxDv, std::abs(posts[k].base.v - truth.v));
    }
  }
  std::printf("goal posts: both found in %d/%d frames; base error max |du| %.2f px, |dv| %.2f px\n",
              bothFound, frames, maxDu, maxDv);
  ASSERT_GE(frames, 10);
  EXPECT_EQ(bothFound, frames);
  EXPECT_LT(maxDu, 3.0);  // integer columns; a post off the axis images asymmetrically
  EXPECT_LT(maxDv, 6.0);  // the lowest white pixel is the post's front, ahead of its axis
}

TEST(VisionGoalPosts, NoGoalNoPosts) {
  const std::filesystem::path dir = NAOKICK_CONFIG_DIR;
  const naokick::motion::MotionConfig mc = naokick::motion::loadMotionConfig(dir);
  nv::CameraView view;
  view.calibration = nv::loadCameraConfig(dir / "camera.yaml").top;
  view.cameraInRobot = nv::cameraInRobot(mc.model, mc.stand.postureRad, nv::Camera::Top, 0.0, 0.0);
  const nv::SceneRenderer renderer(view);
  for (int i = 0; i < 5; ++i) {
    nv::Scene scene = nv::splScene(2.0 - i * 0.3, 0.2 * i, 0.1 * i, Eigen::Vector2d(1.0, 0.0));
    scene.goal.reset();
    EXPECT_TRUE(nv::detectGoalPosts(renderer.render(scene, {2.0, 77}).yuyv).empty()) << i;
  }
}

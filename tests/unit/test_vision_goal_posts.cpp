// Goal-post bases in the top camera's render, against the renderer's ground truth.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "naokick/model/robot.hpp"
#include "naokick/vision/goal_post_detector.hpp"
#include "naokick/vision_offline/scene_renderer.hpp"

namespace nv = naokick::vision;

TEST(VisionGoalPosts, BasesNearTheTruth) {
  const std::filesystem::path dir = NAOKICK_CONFIG_DIR;
  const naokick::model::Robot robot = naokick::model::loadRobot(dir);
  nv::CameraView view;
  view.calibration = nv::loadCameraConfig(dir / "camera.yaml").top;
  view.cameraInRobot = nv::cameraInRobot(robot.model, robot.standRad, nv::Camera::Top, 0.0, 0.0);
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
  const naokick::model::Robot robot = naokick::model::loadRobot(dir);
  nv::CameraView view;
  view.calibration = nv::loadCameraConfig(dir / "camera.yaml").top;
  view.cameraInRobot = nv::cameraInRobot(robot.model, robot.standRad, nv::Camera::Top, 0.0, 0.0);
  const nv::SceneRenderer renderer(view);
  for (int i = 0; i < 5; ++i) {
    nv::Scene scene = nv::splScene(2.0 - i * 0.3, 0.2 * i, 0.1 * i, Eigen::Vector2d(1.0, 0.0));
    scene.goal.reset();
    EXPECT_TRUE(nv::detectGoalPosts(renderer.render(scene, {2.0, 77}).yuyv).empty()) << i;
  }
}

// A lone pole's base is its nearest foot: at the foot's column, not the middle of all the
// columns the pole covers (off the image centre a pole leans, and its top pulls that middle
// aside), and above a field line it stands behind (the line joins its white run from below).
TEST(VisionGoalPosts, APolesBaseIsItsFootAboveALineInFront) {
  const std::filesystem::path dir = NAOKICK_CONFIG_DIR;
  const naokick::model::Robot robot = naokick::model::loadRobot(dir);
  nv::CameraView view;
  view.calibration = nv::loadCameraConfig(dir / "camera.yaml").top;
  view.cameraInRobot =
      nv::cameraInRobot(robot.model, robot.standRad, nv::Camera::Top, 0.0, 25.0 * M_PI / 180.0);
  const nv::SceneRenderer renderer(view);
  struct Case {
    Eigen::Vector2d pole;
    bool lineInFront;
  };
  for (const Case& c : {Case{{2.0, 0.6}, true}, Case{{1.7, 0.55}, false}, Case{{1.7, -0.05}, true},
                        Case{{2.2, -0.5}, false}}) {
    nv::Scene scene;
    scene.poles.push_back({c.pole, 0.05, 0.8});
    // A line 5 cm in front of the pole's foot, across the whole view.
    if (c.lineInFront) scene.lines.push_back({{c.pole.x() - 0.1, -3.0}, {c.pole.x() - 0.1, 3.0}});
    const nv::RenderedFrame frame = renderer.render(scene, {2.0, 3});
    const auto posts = nv::detectGoalPosts(frame.yuyv);
    ASSERT_EQ(posts.size(), 1u) << c.pole.transpose();
    // The lowest image point of the base circle: an image row is a ground line along the
    // camera's x axis ({R} y at head yaw 0), so the circle's point of least x.
    const Eigen::Vector2d foot = c.pole - Eigen::Vector2d(0.05, 0.0);
    const auto footPx = nv::projectToPixel(view, Eigen::Vector3d(foot.x(), foot.y(), 0.0));
    ASSERT_TRUE(footPx);
    std::printf("pole (%.2f, %.2f)%s: base (%.1f, %.1f), foot (%.1f, %.1f) px\n", c.pole.x(),
                c.pole.y(), c.lineInFront ? " behind a line" : "", posts[0].base.u, posts[0].base.v,
                footPx->u, footPx->v);
    EXPECT_NEAR(posts[0].base.u, footPx->u, 2.0) << c.pole.transpose();
    EXPECT_NEAR(posts[0].base.v, footPx->v, 1.5) << c.pole.transpose();
  }
}

// Ground ↔ pixel: the distorted projection against cv::projectPoints, the pinhole round trip,
// the pinhole baseline's error under distortion, undistortion, and the {I} frame.
#include <gtest/gtest.h>

#include <cstdio>
#include <opencv2/calib3d.hpp>
#include <random>
#include <vector>

#include "naokick/model/robot.hpp"
#include "naokick/vision/camera_model.hpp"
#include "naokick/vision/projection.hpp"

namespace nv = naokick::vision;

namespace {

const std::filesystem::path kConfigDir = NAOKICK_CONFIG_DIR;

nv::CameraView dmsView(bool withDistortion) {
  static const naokick::model::Robot robot = naokick::model::loadRobot(kConfigDir);
  static const nv::CameraConfig cc = nv::loadCameraConfig(kConfigDir / "camera.yaml");
  nv::CameraView view;
  view.calibration = cc.bottom;
  if (!withDistortion) view.calibration.distortion = {};
  view.cameraInRobot =
      nv::cameraInRobot(robot.model, robot.standRad, nv::Camera::Bottom, 0.0, 0.4363);
  return view;
}

}  // namespace

TEST(VisionProjection, MatchesOpenCvProjectPoints) {
  const nv::CameraView view = dmsView(true);
  const Eigen::Isometry3d robotInCv =
      Eigen::Isometry3d(nv::openCvFromCameraRotation()) * view.cameraInRobot.inverse();
  const Eigen::Matrix3d r = robotInCv.linear();
  cv::Matx33d rm;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) rm(i, j) = r(i, j);
  cv::Vec3d rvec;
  cv::Rodrigues(rm, rvec);
  const cv::Vec3d tvec(robotInCv.translation().x(), robotInCv.translation().y(),
                       robotInCv.translation().z());
  const nv::Intrinsics& k = view.calibration.intrinsics;
  const nv::Distortion& d = view.calibration.distortion;
  const cv::Matx33d camera(k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
  const std::vector<double> coeffs{d.k1, d.k2, d.p1, d.p2, d.k3};
  std::vector<cv::Point3d> pts;
  for (double x = 0.1; x < 0.6; x += 0.05)
    for (double y = -0.3; y <= 0.3; y += 0.05) pts.emplace_back(x, y, 0.0325);
  std::vector<cv::Point2d> px;
  cv::projectPoints(pts, rvec, tvec, camera, coeffs, px);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto p = nv::projectToPixel(view, {pts[i].x, pts[i].y, pts[i].z});
    ASSERT_TRUE(p);
    EXPECT_NEAR(p->u, px[i].x, 1e-6);
    EXPECT_NEAR(p->v, px[i].y, 1e-6);
  }
}

TEST(VisionProjection, PinholeRoundTripWithoutDistortion) {
  const nv::CameraView view = dmsView(false);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uu(0.0, 639.0), vv(0.0, 479.0);
  int n = 0;
  for (int i = 0; i < 500; ++i) {
    const nv::Pixel px{uu(rng), vv(rng)};
    for (double h : {0.0, 0.0325}) {
      const auto g = nv::pixelToGroundPinhole(view, px, h);
      ASSERT_TRUE(g);  // at 25° pitch the bottom camera sees only ground
      EXPECT_NEAR(g->z(), h, 1e-12);
      const auto back = nv::projectToPixel(view, *g);
      ASSERT_TRUE(back);
      EXPECT_NEAR(back->u, px.u, 1e-9);
      EXPECT_NEAR(back->v, px.v, 1e-9);
      // ground → pixel → ground
      const auto g2 = nv::pixelToGroundPinhole(view, *back, h);
      ASSERT_TRUE(g2);
      EXPECT_LT((*g2 - *g).norm(), 1e-9);
      ++n;
    }
  }
  EXPECT_EQ(n, 1000);
}

TEST(VisionProjection, UndistortedRoundTripWithDistortion) {
  const nv::CameraView view = dmsView(true);
  for (double x = 0.15; x < 0.6; x += 0.03)
    for (double y = -0.3; y <= 0.3; y += 0.03) {
      const Eigen::Vector3d g(x, y, 0.0325);
      const auto px = nv::projectToPixel(view, g);
      ASSERT_TRUE(px);
      const auto back = nv::pixelToGroundUndistorted(view, *px, 0.0325);
      ASSERT_TRUE(back);
      EXPECT_LT((*back - g).norm(), 1e-7) << x << " " << y;
    }
}

TEST(VisionProjection, PinholeErrorGrowsTowardTheCorners) {
  const nv::CameraView view = dmsView(true);
  auto pinholeError = [&](const nv::Pixel& px) {
    const auto truth = nv::pixelToGroundUndistorted(view, px, 0.0);
    const auto pinhole = nv::pixelToGroundPinhole(view, px, 0.0);
    EXPECT_TRUE(truth && pinhole);
    return (*truth - *pinhole).norm();
  };
  const double centre = pinholeError({319.5, 239.5});
  EXPECT_LT(centre, 1e-9);
  const double midEdge = pinholeError({639.0, 239.5});
  std::printf(
      "pinhole ground error at z = 0: centre %.2e m, mid right edge %.4f m, corner (0,479) %.4f m, "
      "(0,0) %.4f m\n",
      centre, midEdge, pinholeError({0, 479}), pinholeError({0, 0}));
  for (const nv::Pixel corner :
       {nv::Pixel{0, 0}, nv::Pixel{639, 0}, nv::Pixel{0, 479}, nv::Pixel{639, 479}}) {
    const double e = pinholeError(corner);
    EXPECT_GT(e, centre + 0.005) << corner.u << "," << corner.v;
  }
  EXPECT_GT(midEdge, centre);
  EXPECT_GT(pinholeError({0, 479}), pinholeError({160, 360}));
}

TEST(VisionProjection, ImageFrameBothWays) {
  const nv::ImagePoint bottomMiddle = nv::pixelToImageFrame({320.0, 480.0});
  EXPECT_DOUBLE_EQ(bottomMiddle.x, 0.0);
  EXPECT_DOUBLE_EQ(bottomMiddle.y, 0.0);
  const nv::ImagePoint topLeft = nv::pixelToImageFrame({0.0, 0.0});
  EXPECT_DOUBLE_EQ(topLeft.x, 480.0);  // up
  EXPECT_DOUBLE_EQ(topLeft.y, 320.0);  // left
  const nv::ImagePoint p = nv::pixelToImageFrame({100.25, 400.5});
  EXPECT_DOUBLE_EQ(p.x, 79.5);
  EXPECT_DOUBLE_EQ(p.y, 219.75);
  const nv::Pixel back = nv::imageFrameToPixel(p);
  EXPECT_DOUBLE_EQ(back.u, 100.25);
  EXPECT_DOUBLE_EQ(back.v, 400.5);
  const nv::Pixel q = nv::imageFrameToPixel({10.0, -20.0});
  EXPECT_DOUBLE_EQ(q.u, 340.0);
  EXPECT_DOUBLE_EQ(q.v, 470.0);
}

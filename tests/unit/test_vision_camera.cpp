// The camera model: intrinsics from the FoV, camera.yaml errors, the camera frame conversion and
// the camera pose in {R} through the kinematic chain.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "naokick/config/config_error.hpp"
#include "naokick/model/robot.hpp"
#include "naokick/vision/camera_model.hpp"

namespace nv = naokick::vision;
namespace fs = std::filesystem;

namespace {

const fs::path kConfigDir = NAOKICK_CONFIG_DIR;
constexpr double kDeg = std::numbers::pi / 180.0;

std::string readFile(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), {}};
}

/// camera.yaml with one substring replaced, written to a temp file; the error names file and key.
std::string loadError(const std::string& from, const std::string& to) {
  std::string text = readFile(kConfigDir / "camera.yaml");
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  text.replace(pos, from.size(), to);
  const fs::path file =
      fs::temp_directory_path() / ("naokick_camera_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(file) << text;
  try {
    nv::loadCameraConfig(file);
  } catch (const naokick::config::ConfigError& e) {
    fs::remove(file);
    return e.what();
  }
  fs::remove(file);
  return "no error";
}

}  // namespace

TEST(VisionCamera, IntrinsicsFromFieldOfView) {
  const nv::CameraConfig cfg = nv::loadCameraConfig(kConfigDir / "camera.yaml");
  for (const nv::CameraCalibration* c : {&cfg.top, &cfg.bottom}) {
    EXPECT_EQ(c->intrinsics.width, 640);
    EXPECT_EQ(c->intrinsics.height, 480);
    EXPECT_NEAR(c->intrinsics.fx, 320.0 / std::tan(28.15 * kDeg), 1e-9);
    EXPECT_NEAR(c->intrinsics.fy, 240.0 / std::tan(21.85 * kDeg), 1e-9);
    EXPECT_NEAR(c->intrinsics.fx, 600.0, 3.0);
    EXPECT_NEAR(c->intrinsics.fy, 600.0, 3.0);
    EXPECT_DOUBLE_EQ(c->intrinsics.cx, 319.5);
    EXPECT_DOUBLE_EQ(c->intrinsics.cy, 239.5);
    EXPECT_LT(c->distortion.k1, 0.0);  // barrel
    EXPECT_FALSE(c->distortion.isZero());
  }
  EXPECT_NEAR(nv::focalFromFov(90.0 * kDeg, 640), 320.0, 1e-9);
}

TEST(VisionCamera, ConfigErrorsNameFileAndKey) {
  std::string e = loadError("k1: -0.08", "k1: banana");
  EXPECT_NE(e.find("naokick_camera_"), std::string::npos) << e;
  EXPECT_NE(e.find("k1"), std::string::npos) << e;
  e = loadError("vertical_fov_deg: 43.7", "vertical_fov_deg: 400");
  EXPECT_NE(e.find("vertical_fov_deg"), std::string::npos) << e;
  e = loadError("saturation_min: 90", "saturation_mn: 90");
  EXPECT_NE(e.find("saturation_min"), std::string::npos) << e;
  e = loadError("bottom:", "bottm:");
  EXPECT_NE(e.find("bottom"), std::string::npos) << e;
  EXPECT_THROW(nv::loadCameraConfig(kConfigDir / "no_such_camera.yaml"),
               naokick::config::ConfigError);
}

TEST(VisionCamera, CameraFrameToOpenCvFrame) {
  // The optical axis, left and up of the project's camera frame are OpenCV's +z, −x and −y.
  EXPECT_TRUE(nv::cameraToOpenCv({1, 0, 0}).isApprox(Eigen::Vector3d(0, 0, 1)));
  EXPECT_TRUE(nv::cameraToOpenCv({0, 1, 0}).isApprox(Eigen::Vector3d(-1, 0, 0)));
  EXPECT_TRUE(nv::cameraToOpenCv({0, 0, 1}).isApprox(Eigen::Vector3d(0, -1, 0)));
  const Eigen::Vector3d p(0.3, -1.2, 2.5);
  EXPECT_TRUE(nv::openCvToCamera(nv::cameraToOpenCv(p)).isApprox(p, 1e-15));
  EXPECT_TRUE((nv::openCvFromCameraRotation() * p).isApprox(nv::cameraToOpenCv(p), 1e-15));
  const Eigen::Matrix3d r = nv::openCvFromCameraRotation();
  EXPECT_TRUE((r * r.transpose()).isIdentity(1e-15));
  EXPECT_NEAR(r.determinant(), 1.0, 1e-15);  // a rotation, not a reflection
}

TEST(VisionCamera, BottomCameraPoseInRobotFrame) {
  const naokick::model::Robot robot = naokick::model::loadRobot(kConfigDir);
  const Eigen::Isometry3d cam =
      nv::cameraInRobot(robot.model, robot.standRad, nv::Camera::Bottom, 0.0, 0.4363);
  // The head is roughly half a metre above the ground, above the feet, looking down and forward.
  EXPECT_GT(cam.translation().z(), 0.35);
  EXPECT_LT(cam.translation().z(), 0.55);
  EXPECT_NEAR(cam.translation().y(), 0.0, 1e-6);
  EXPECT_LT(std::abs(cam.translation().x()), 0.1);
  const Eigen::Vector3d axis = cam.linear().col(0);
  EXPECT_NEAR(axis.y(), 0.0, 1e-9);
  // Pitched down by about the mount's 39.7° + 25° (+ the torso's stand pitch).
  const double down = std::atan2(-axis.z(), axis.x());
  EXPECT_NEAR(down, (39.7 + 25.0) * kDeg, 10.0 * kDeg);
  // Yawing the head turns the optical axis left.
  const Eigen::Isometry3d yawed =
      nv::cameraInRobot(robot.model, robot.standRad, nv::Camera::Bottom, 0.5, 0.4363);
  EXPECT_GT(yawed.linear().col(0).y(), 0.2);
}

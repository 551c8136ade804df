#include "naokick/vision/camera_model.hpp"

#include <cmath>
#include <numbers>

#include "naokick/config/yaml_reader.hpp"
#include "naokick/model/center_of_mass.hpp"

namespace naokick::vision {

double focalFromFov(double fovRad, int pixels) {
  return (static_cast<double>(pixels) / 2.0) / std::tan(fovRad / 2.0);
}

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

CameraCalibration loadCalibration(const config::YamlNode& cam, int width, int height) {
  CameraCalibration c;
  c.intrinsics.width = width;
  c.intrinsics.height = height;
  const double hfov = cam.number("horizontal_fov_deg", 10.0, 170.0) * kDeg;
  const double vfov = cam.number("vertical_fov_deg", 10.0, 170.0) * kDeg;
  c.intrinsics.fx = focalFromFov(hfov, width);
  c.intrinsics.fy = focalFromFov(vfov, height);
  // The image centre in OpenCV's pixel-centre convention; a calibration may override it.
  c.intrinsics.cx = cam.has("cx") ? cam.number("cx", 0.0, width) : (width - 1) / 2.0;
  c.intrinsics.cy = cam.has("cy") ? cam.number("cy", 0.0, height) : (height - 1) / 2.0;
  const config::YamlNode d = cam.child("distortion");
  c.distortion.k1 = d.number("k1", -1.0, 1.0);
  c.distortion.k2 = d.number("k2", -1.0, 1.0);
  c.distortion.p1 = d.number("p1", -0.1, 0.1);
  c.distortion.p2 = d.number("p2", -0.1, 0.1);
  c.distortion.k3 = d.number("k3", -1.0, 1.0);
  return c;
}

}  // namespace

CameraConfig loadCameraConfig(const std::filesystem::path& file) {
  return readCameraConfig(config::YamlNode::load(file));
}

CameraConfig readCameraConfig(const config::YamlNode& root) {
  const config::YamlNode image = root.child("image");
  const int width = image.integer("width", 16, 4096);
  const int height = image.integer("height", 16, 4096);
  CameraConfig cfg;
  cfg.top = loadCalibration(root.child("top"), width, height);
  cfg.bottom = loadCalibration(root.child("bottom"), width, height);
  const config::YamlNode b = root.child("ball_detector");
  BallDetectorParams& p = cfg.ballDetector;
  p.hueLowMax = b.integer("hue_low_max", 0, 179);
  p.hueHighMin = b.integer("hue_high_min", 0, 180);
  p.saturationMin = b.integer("saturation_min", 0, 255);
  p.valueMin = b.integer("value_min", 0, 255);
  p.minAreaPx = b.integer("min_area_px", 1, 1000000);
  p.minFillRatio = b.number("min_fill_ratio", 0.0, 1.0);
  p.minCircularity = b.number("min_circularity", 0.0, 1.0);
  return cfg;
}

Eigen::Vector3d cameraToOpenCv(const Eigen::Vector3d& p) { return {-p.y(), -p.z(), p.x()}; }

Eigen::Vector3d openCvToCamera(const Eigen::Vector3d& p) { return {p.z(), -p.x(), -p.y()}; }

Eigen::Matrix3d openCvFromCameraRotation() {
  Eigen::Matrix3d r;
  r << 0, -1, 0,  //
      0, 0, -1,   //
      1, 0, 0;
  return r;
}

Eigen::Isometry3d cameraInRobot(const model::RobotModel& model, const model::JointAngles& posture,
                                Camera camera, double headYawRad, double headPitchRad) {
  model::JointAngles q = posture;
  q[lola::index(lola::Joint::HeadYaw)] = headYawRad;
  q[lola::index(lola::Joint::HeadPitch)] = headPitchRad;
  return model::robotFrameInTorso(model, q).inverse() *
         model::cameraInTorso(model, camera, headYawRad, headPitchRad);
}

}  // namespace naokick::vision

#pragma once
// The NAO v6 camera model: pinhole intrinsics and OpenCV radial/tangential distortion per camera
// (config/camera.yaml), the camera pose in {R} from the kinematic chain, and the one conversion
// between the project's camera frame and OpenCV's.

#include <Eigen/Geometry>
#include <filesystem>

#include "naokick/config/yaml_reader.hpp"
#include "naokick/model/forward_kinematics.hpp"
#include "naokick/model/robot_model.hpp"

namespace naokick::vision {

using model::Camera;

/// Pinhole intrinsics in px (OpenCV convention: u = column, v = row, pixel centres at integers).
struct Intrinsics {
  int width = 640;
  int height = 480;
  double fx = 0.0;
  double fy = 0.0;
  double cx = 0.0;
  double cy = 0.0;
};

/// OpenCV's radial/tangential model, coefficients in OpenCV's order (k1, k2, p1, p2, k3).
struct Distortion {
  double k1 = 0.0;
  double k2 = 0.0;
  double p1 = 0.0;
  double p2 = 0.0;
  double k3 = 0.0;
  bool isZero() const { return k1 == 0.0 && k2 == 0.0 && p1 == 0.0 && p2 == 0.0 && k3 == 0.0; }
};

struct CameraCalibration {
  Intrinsics intrinsics;
  Distortion distortion;
};

/// Colour thresholds and shape checks of the red-ball detector (OpenCV HSV: H in [0, 180)).
struct BallDetectorParams {
  int hueLowMax = 10;  // red: H ≤ hueLowMax or H ≥ hueHighMin
  int hueHighMin = 170;
  int saturationMin = 90;
  int valueMin = 40;
  int minAreaPx = 20;
  double minFillRatio = 0.6;    // blob area / area of its minimum enclosing circle
  double minCircularity = 0.6;  // 4πA / P²
};

struct CameraConfig {
  CameraCalibration top;
  CameraCalibration bottom;
  BallDetectorParams ballDetector;
  const CameraCalibration& of(Camera c) const { return c == Camera::Top ? top : bottom; }
};

/// The focal length in px that gives a full field of view `fovRad` across `pixels`:
/// f = (pixels / 2) / tan(fov / 2).
double focalFromFov(double fovRad, int pixels);

/// Loads camera.yaml. Throws config::ConfigError naming the file and the key at fault.
CameraConfig loadCameraConfig(const std::filesystem::path& file);
/// The same from camera.yaml already read (and layered: config::ConfigDir::load).
CameraConfig readCameraConfig(const config::YamlNode& root);

/// The project's camera frame (x along the optical axis, y left, z up) to OpenCV's camera frame
/// (z along the optical axis, x right, y down): (x, y, z) ↦ (−y, −z, x).
Eigen::Vector3d cameraToOpenCv(const Eigen::Vector3d& pCamera);
/// The inverse: OpenCV's (x, y, z) ↦ the project's (z, −x, −y).
Eigen::Vector3d openCvToCamera(const Eigen::Vector3d& pOpenCv);
/// The rotation R with cameraToOpenCv(p) = R p.
Eigen::Matrix3d openCvFromCameraRotation();

/// The camera frame (project convention) in {R}: robotFrameInTorso(q)⁻¹ · cameraInTorso(...),
/// with q = `posture` with its HeadYaw and HeadPitch replaced by the given angles.
Eigen::Isometry3d cameraInRobot(const model::RobotModel& model, const model::JointAngles& posture,
                                Camera camera, double headYawRad, double headPitchRad);

/// One camera at one pose: what the projection functions need.
struct CameraView {
  CameraCalibration calibration;
  Eigen::Isometry3d cameraInRobot = Eigen::Isometry3d::Identity();  // project camera frame
};

}  // namespace naokick::vision

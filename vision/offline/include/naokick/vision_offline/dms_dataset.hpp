#pragma once
// The DMS data (paper §II-B, first step): pairs of an object's pixel in one camera image and its
// ground point (x_R, y_R) in {R}. The paper measured 425 + 20 pairs by hand on a real NAO; here
// they come from the SYNTHETIC camera (config/camera.yaml, its distortion assumed): a ground
// point is projected through the distorted camera at the robot's stand posture, and the
// detector's pixel error is modelled as Gaussian noise on that pixel. Not real-time safe.

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "naokick/config/config_dir.hpp"
#include "naokick/model/forward_kinematics.hpp"
#include "naokick/model/robot_model.hpp"
#include "naokick/vision/camera_model.hpp"
#include "naokick/vision/dms_config.hpp"
#include "naokick/vision/projection.hpp"

namespace naokick::vision {

struct DmsSample {
  Pixel pixel;      // as measured (true pixel + modelled detector noise), OpenCV u, v
  Pixel truePixel;  // the exact projection
  double headYawRad = 0.0;
  double headPitchRad = 0.0;
  Eigen::Vector2d groundR = Eigen::Vector2d::Zero();  // the truth, m in {R}
};

/// The robot's geometry the camera pose comes from: the model and its stand posture.
struct DmsGeometry {
  model::RobotModel model;
  model::JointAngles standPosture{};
  CameraConfig cameras;
  /// The view of one camera with the head at (yaw, pitch) in the stand posture.
  CameraView view(Camera camera, double headYawRad, double headPitchRad) const;
};

/// Loads nao_v6.yaml (with its stand), joints.yaml and camera.yaml from `configDir`, with the
/// robot's overrides.
DmsGeometry loadDmsGeometry(const config::ConfigDir& configDir);

/// `count` samples spread uniformly over the image (the network's input space), each kept only
/// if its viewing ray meets the object's height plane within maxDistanceM; deterministic for a
/// seed. Throws std::invalid_argument if the camera sees no such ground.
std::vector<DmsSample> sampleDms(const DmsGeometry& geometry, const DmsTask& task, int count,
                                 std::uint64_t seed);

/// The network's input for a sample: {I} (x_I, y_I) px, then head yaw and pitch (rad) if
/// task.headPoseInput.
Eigen::VectorXd dmsInput(const DmsTask& task, const Pixel& pixel, double headYawRad,
                         double headPitchRad);
/// Inputs (n × 2 or n × 4) and targets (n × 2) for training.
void dmsMatrices(const DmsTask& task, const std::vector<DmsSample>& samples,
                 Eigen::MatrixXd& inputs, Eigen::MatrixXd& targets);

/// CSV with a header: u,v,x_I,y_I,head_yaw_rad,head_pitch_rad,x_R,y_R,u_true,v_true.
void writeDmsCsv(const std::vector<DmsSample>& samples, const std::filesystem::path& file);
/// Reads writeDmsCsv's files; throws std::runtime_error naming the file and line at fault.
std::vector<DmsSample> readDmsCsv(const std::filesystem::path& file);

}  // namespace naokick::vision

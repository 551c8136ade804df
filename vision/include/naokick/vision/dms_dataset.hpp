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

#include "naokick/motion/kinematics/forward_kinematics.hpp"
#include "naokick/motion/kinematics/robot_model.hpp"
#include "naokick/vision/camera_model.hpp"
#include "naokick/vision/projection.hpp"

namespace naokick::vision {

/// What one DMS network places: an object of one height seen by one camera, at one head pose
/// (the paper's α = 0°, β = 25°) or — for the head-pose network — anywhere in a head range.
struct DmsTask {
  Camera camera = Camera::Bottom;
  double pointHeightM = 0.0325;              // the ball centre's height; 0 for a goal-post base
  double headYawRad = 0.0;                   // the fixed pose (α)
  double headPitchRad = 0.4363323129985824;  // β = 25°
  bool headPoseInput = false;                // the network also takes head yaw and pitch
  double headYawMinRad = 0.0;                // the head range sampled when headPoseInput
  double headYawMaxRad = 0.0;
  double headPitchMinRad = 0.0;
  double headPitchMaxRad = 0.0;
  double maxDistanceM = 5.0;  // ground points farther than this from {R}'s origin are not sampled
  double marginPx = 0.0;      // the pixel stays this far inside the image (a whole ball is seen)
  double pixelNoisePx = 0.1;  // σ of the modelled detector error per pixel axis
  std::string describe() const;
};

struct DmsSample {
  Pixel pixel;      // as measured (true pixel + modelled detector noise), OpenCV u, v
  Pixel truePixel;  // the exact projection
  double headYawRad = 0.0;
  double headPitchRad = 0.0;
  Eigen::Vector2d groundR = Eigen::Vector2d::Zero();  // the truth, m in {R}
};

/// The robot's geometry the camera pose comes from: the model and its stand posture.
struct DmsGeometry {
  motion::kinematics::RobotModel model;
  motion::kinematics::JointAngles standPosture{};
  CameraConfig cameras;
  /// The view of one camera with the head at (yaw, pitch) in the stand posture.
  CameraView view(Camera camera, double headYawRad, double headPitchRad) const;
};

/// Loads nao_v6.yaml, joints.yaml, motion.yaml (the stand) and camera.yaml from `configDir`.
DmsGeometry loadDmsGeometry(const std::filesystem::path& configDir);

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

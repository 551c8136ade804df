#include "naokick/sim_camera/sim_camera.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <system_error>

#include "naokick/model/forward_kinematics.hpp"
#include "naokick/model/robot.hpp"
#include "naokick/vision/camera_model.hpp"
#include "naokick/vision/image_io.hpp"

namespace naokick::sim_camera {
namespace {

/// Where the world's origin (the stand's {R} at the start) lies on the renderer's field: 2.5 m
/// in front of the opponent goal, facing it (naokick-tool render's default).
constexpr double kFieldXM = 2.5;

double yawOf(const Eigen::Isometry3d& t) { return std::atan2(t.linear()(1, 0), t.linear()(0, 0)); }

}  // namespace

struct SimCamera::Impl {
  model::Robot robot;
  vision::CameraConfig cameras;
  vision::SceneRenderer renderer;
  Impl(model::Robot r, vision::CameraConfig c, model::Camera camera)
      : robot(std::move(r)),
        cameras(std::move(c)),
        renderer(vision::CameraView{cameras.of(camera), {}}) {}
};

Eigen::Isometry3d robotFrameInWorld(const physics::SimBody& body) {
  const Eigen::Vector3d l = body.footInWorld(true).translation();
  const Eigen::Vector3d r = body.footInWorld(false).translation();
  const double yl = yawOf(body.footInWorld(true));
  const double yr = yawOf(body.footInWorld(false));
  const double yaw = yl + std::remainder(yr - yl, 2.0 * std::numbers::pi) / 2.0;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d((l.x() + r.x()) / 2.0, (l.y() + r.y()) / 2.0, 0.0);
  t.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return t;
}

SimCamera::SimCamera(const config::ConfigDir& configDir, SimCameraOptions options)
    : options_(std::move(options)) {
  if (options_.imagePath.extension() != ".png")
    throw std::invalid_argument(
        fmt::format("--camera-image {}: must be a .png file", options_.imagePath.string()));
  if (options_.everyFrames < 1)
    throw std::invalid_argument("--camera-every must be at least 1 frame");
  impl_ = std::make_unique<Impl>(model::loadRobot(configDir),
                                 vision::readCameraConfig(configDir.load("camera.yaml")),
                                 options_.camera);
}

SimCamera::~SimCamera() = default;

void SimCamera::onFrame(std::uint64_t frame, const physics::SimSource& sim) {
  if (frame % static_cast<std::uint64_t>(options_.everyFrames) != 0) return;
  const physics::SimBody& body = sim.body();
  const model::RobotModel& model = impl_->robot.model;
  const lola::JointArray<float> q = body.jointPositions();
  const double headYaw = q[lola::Joint::HeadYaw];
  const double headPitch = q[lola::Joint::HeadPitch];
  const Eigen::Isometry3d rInWorld = robotFrameInWorld(body);
  impl_->renderer.setCameraInRobot(
      rInWorld.inverse() * body.torsoInWorld() *
      model::cameraInTorso(model, options_.camera, headYaw, headPitch));
  const Eigen::Vector3d ball = rInWorld.inverse() * body.ballPositionM();
  const double yaw = yawOf(rInWorld);
  const Eigen::Vector2d field = Eigen::Vector2d(kFieldXM, 0.0) + rInWorld.translation().head<2>();
  const vision::RenderedFrame f = impl_->renderer.render(
      vision::splScene(field.x(), field.y(), yaw, Eigen::Vector2d(ball.x(), ball.y())),
      {2.0, frame + 1});
  cv::Mat bgr;
  cv::cvtColor(f.yuyv, bgr, cv::COLOR_YUV2BGR_YUYV);
  std::filesystem::path tmp = options_.imagePath;
  tmp.replace_extension(".tmp.png");
  if (const std::string error = vision::writeImage(tmp, bgr); !error.empty())
    throw std::runtime_error(fmt::format("--camera-image: {}", error));
  std::error_code ec;
  std::filesystem::rename(tmp, options_.imagePath, ec);
  if (ec)
    throw std::runtime_error(fmt::format("--camera-image: cannot rename {} to {}: {}", tmp.string(),
                                         options_.imagePath.string(), ec.message()));
  ++written_;
}

std::span<const char> SimSourceWithCamera::nextFrame(std::uint64_t frame) {
  const std::span<const char> bytes = sim_->nextFrame(frame);
  if (!bytes.empty()) camera_->onFrame(frame, *sim_);
  return bytes;
}

}  // namespace naokick::sim_camera

#include "naokick/experiment/experiment_dms.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "naokick/lola/joints.hpp"
#include "naokick/vision/image_io.hpp"

namespace naokick::tool {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

// Where the robot stands on the field in the rendered scene: scripts/demo's pose, 2 m from the
// centre facing the opponent goal. Only lines and the far goal depend on it; the bottom camera
// sees the ground at the feet, and the experiments' targets are points, not that goal.
constexpr double kFieldXM = 2.0;
constexpr double kFieldYM = 0.0;
constexpr double kFieldHeadingRad = 0.0;

std::string headText(const HeadPose& h) {
  return fmt::format("head yaw {:.1f} deg, pitch {:.1f} deg", h.yawRad * kRadToDeg,
                     h.pitchRad * kRadToDeg);
}

DmsEstimate failed(std::string reason, std::string message, cv::Mat frame = {}) {
  DmsEstimate e;
  e.reason = std::move(reason);
  e.message = std::move(message);
  e.yuyv = std::move(frame);
  return e;
}

DmsEstimate placedAt(const Eigen::Vector2d& groundM, const vision::Pixel& pixel,
                     const vision::DmsNetworkConfig& network, cv::Mat frame) {
  DmsEstimate e;
  e.groundM = groundM;
  e.pixel = pixel;
  e.network = network.name;
  e.yuyv = std::move(frame);
  return e;
}

}  // namespace

HeadPose autoKickHeadPose(const vision::DmsConfig& dms, const vision::DmsGeometry& geometry) {
  if (const auto head = dms.ballLookHeadPose()) return {head->yawRad, head->pitchRad};
  return {geometry.standPosture[lola::index(lola::Joint::HeadYaw)],
          geometry.standPosture[lola::index(lola::Joint::HeadPitch)]};
}

std::uint64_t dmsFrameSeed(std::uint64_t experimentSeed, int trialIndex) {
  // splitmix64 of the pair: neighbouring seeds and indices give unrelated noise.
  std::uint64_t z = experimentSeed * 0x9E3779B97F4A7C15ull + static_cast<std::uint64_t>(trialIndex);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

DmsEstimator::DmsEstimator(const std::filesystem::path& configDir, std::optional<HeadPose> head)
    : geometry_(vision::loadDmsGeometry(configDir)),
      dms_(vision::loadDmsConfig(configDir / "dms.yaml")),
      head_(head ? *head : autoKickHeadPose(dms_, geometry_)),
      placer_(dms_),
      perception_(geometry_.cameras, placer_),
      bottomRenderer_(geometry_.view(vision::Camera::Bottom, head_.yawRad, head_.pitchRad)),
      topRenderer_(geometry_.view(vision::Camera::Top, head_.yawRad, head_.pitchRad)) {}

DmsEstimate DmsEstimator::ball(const Eigen::Vector2d& ballR, std::uint64_t seed) const {
  const vision::DmsNetworkConfig* network =
      placer_.select(vision::DmsObject::Ball, vision::Camera::Bottom, head_.yawRad, head_.pitchRad);
  if (network == nullptr)
    return failed("dms-no-network", fmt::format("dms: no ball network of dms.yaml serves the "
                                                "bottom camera at {}",
                                                headText(head_)));
  vision::RenderOptions noise;  // the renderer's own pixel noise
  noise.seed = seed;
  const vision::RenderedFrame frame =
      bottomRenderer_.render(vision::splScene(kFieldXM, kFieldYM, kFieldHeadingRad, ballR), noise);
  const vision::PlacedPoint p = perception_.ball(frame.yuyv, head_.yawRad, head_.pitchRad);
  if (!p.seen)
    return failed("dms-ball-not-found", "dms: ball not found in the rendered frame", frame.yuyv);
  if (!p.placed) {
    // The network serves the pose (checked above): Perception leaves a border ball unplaced.
    return failed("dms-ball-at-border",
                  fmt::format("dms: ball at ({:.1f}, {:.1f}) px is cut by the rendered frame's "
                              "border, not placed",
                              p.u, p.v),
                  frame.yuyv);
  }
  return placedAt({p.xM, p.yM}, {p.u, p.v}, *network, frame.yuyv);
}

DmsEstimate DmsEstimator::target(const Eigen::Vector2d& targetR, std::uint64_t seed) const {
  const vision::DmsNetworkConfig* network =
      placer_.select(vision::DmsObject::Target, vision::Camera::Top, head_.yawRad, head_.pitchRad);
  if (network == nullptr)
    return failed("dms-no-target-network", fmt::format("dms: no target network of dms.yaml "
                                                       "serves the top camera at {}",
                                                       headText(head_)));
  vision::Scene scene = vision::splScene(kFieldXM, kFieldYM, kFieldHeadingRad, std::nullopt);
  scene.goal.reset();
  scene.poles.push_back({targetR, kTargetPoleRadiusM, kTargetPoleHeightM});
  vision::RenderOptions noise;
  noise.seed = seed;
  const vision::RenderedFrame frame = topRenderer_.render(scene, noise);
  vision::PlacedPoint pole, second;
  perception_.goalPosts(frame.yuyv, head_.yawRad, head_.pitchRad, pole, second);
  if (!pole.seen)
    return failed("dms-target-not-found",
                  fmt::format("dms: no pole found in the rendered top camera frame (target at "
                              "{:.3f}, {:.3f} m)",
                              targetR.x(), targetR.y()),
                  frame.yuyv);
  if (second.seen)
    return failed("dms-target-ambiguous",
                  fmt::format("dms: more than one post in the rendered top camera frame, at "
                              "({:.1f}, {:.1f}) and ({:.1f}, {:.1f}) px; one target pole expected",
                              pole.u, pole.v, second.u, second.v),
                  frame.yuyv);
  if (!pole.placed)
    return failed("dms-target-not-placed",
                  fmt::format("dms: the pole's base at ({:.1f}, {:.1f}) px is outside what the "
                              "target network '{}' places",
                              pole.u, pole.v, network->name),
                  frame.yuyv);
  // An image row is a ground line across the camera's view direction, so the lowest pixel of
  // the pole's base circle is its point nearest along that direction: the axis is one radius
  // further along it (head yaw; not along the ray to the camera, 15 mm aside at 0.55 m left).
  const Eigen::Vector2d foot(pole.xM, pole.yM);
  const Eigen::Vector2d forward(std::cos(head_.yawRad), std::sin(head_.yawRad));
  return placedAt(foot + kTargetPoleRadiusM * forward, {pole.u, pole.v}, *network, frame.yuyv);
}

void writeDmsFramePng(const DmsEstimate& estimate, const std::string& path) {
  if (estimate.yuyv.empty()) return;
  cv::Mat bgr;
  cv::cvtColor(estimate.yuyv, bgr, cv::COLOR_YUV2BGR_YUYV);
  if (const std::string error = vision::writeImage(path, bgr); !error.empty()) {
    throw std::runtime_error(fmt::format("cannot write '{}': {}", path, error));
  }
}

}  // namespace naokick::tool

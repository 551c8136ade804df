#pragma once
// naokick-tool experiment --dms: the ball and the target the planner is given come from the DMS
// instead of the nominal spots, as in the paper's §II ("the coordinate of the football and the
// target point"). A bottom camera frame with the ball where fakelola puts it, and a top camera
// frame with a white pole standing on the target point, are rendered (the project's ray-cast
// renderer, its pixel noise, a seed per trial); the ball and the pole's base are found and
// placed on the ground by the same Perception and DmsPlacer naokick --auto uses, with the head
// at the pose naokick --auto stands with. See docs/experiments.md.

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <opencv2/core.hpp>
#include <optional>
#include <string>

#include "naokick/vision/dms_config.hpp"
#include "naokick/vision/dms_placer.hpp"
#include "naokick/vision/perception.hpp"
#include "naokick/vision_offline/dms_dataset.hpp"
#include "naokick/vision_offline/scene_renderer.hpp"

namespace naokick::tool {

using HeadPose = vision::HeadAngles;

/// The head pose naokick --auto stands with: DmsConfig::ballLookHeadPose, or the stand
/// posture's head (motion.yaml) when that network takes the head pose as an input.
HeadPose autoKickHeadPose(const vision::DmsConfig& dms, const vision::DmsGeometry& geometry);

/// The render noise's seed of one trial: a mix of the experiment's seed and the trial's index,
/// so that trials differ and the same (seed, index) gives the same frame. A sweep's settings
/// share it, as they share the placement errors.
std::uint64_t dmsFrameSeed(std::uint64_t experimentSeed, int trialIndex);

/// The target pole's size: an SPL goal post's (as the renderer's goal), without its goal.
inline constexpr double kTargetPoleRadiusM = 0.05;
inline constexpr double kTargetPoleHeightM = 0.8;

/// One estimate. reason "ok" with the object placed; otherwise a failed trial's reason
/// ("dms-no-network", "dms-ball-not-found", "dms-ball-at-border", "dms-no-target-network",
/// "dms-target-not-found", "dms-target-ambiguous", "dms-target-not-placed") and its message.
struct DmsEstimate {
  std::string reason = "ok";
  std::string message;
  Eigen::Vector2d groundM = Eigen::Vector2d::Zero();  // the DMS's ground point in {R}
  vision::Pixel pixel;  // the detected ball centre, or the pole's base
  std::string network;  // the network that placed it
  cv::Mat yuyv;         // the rendered frame (empty without one)
  bool ok() const { return reason == "ok"; }
};

class DmsEstimator {
 public:
  /// Loads nao_v6, joints, motion, camera and dms.yaml and the networks' weights from
  /// `configDir`. The head at autoKickHeadPose, or at `head` (tests: a pose no network
  /// serves). Throws config::ConfigError.
  explicit DmsEstimator(const std::filesystem::path& configDir,
                        std::optional<HeadPose> head = std::nullopt);

  /// Renders the bottom camera frame of the ball at `ballR` (its ground point in {R}) with the
  /// renderer's default noise and `seed`, and places what the detector finds. Never throws for
  /// a ball it cannot see.
  DmsEstimate ball(const Eigen::Vector2d& ballR, std::uint64_t seed) const;

  /// Renders the top camera frame of the field (its lines; no goal, which would be posts too)
  /// with a pole standing on `targetR`, finds the one post and places its base with the target
  /// network. The detector's base is the pole's foot nearest along the camera's view
  /// direction; the estimate is its axis, one radius further along it. Never throws for a pole
  /// it cannot see or tell apart.
  DmsEstimate target(const Eigen::Vector2d& targetR, std::uint64_t seed) const;

  const HeadPose& head() const { return head_; }

 private:
  vision::DmsGeometry geometry_;
  vision::DmsConfig dms_;
  HeadPose head_;
  vision::DmsPlacer placer_;
  vision::Perception perception_;  // holds a reference to placer_
  vision::SceneRenderer bottomRenderer_;
  vision::SceneRenderer topRenderer_;
};

/// The frame as a BGR PNG (for the trial's folder). Throws std::runtime_error when it cannot.
void writeDmsFramePng(const DmsEstimate& estimate, const std::string& path);

}  // namespace naokick::tool

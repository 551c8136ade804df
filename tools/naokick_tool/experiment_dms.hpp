#pragma once
// naokick-tool experiment --dms: the ball the planner is given comes from the DMS instead of
// the nominal spot. A bottom camera frame of the scene with the ball where fakelola puts it is
// rendered (the project's ray-cast renderer, its pixel noise, a seed per trial), the ball is
// detected and placed on the ground by the same Perception::ball and DmsPlacer naokick --auto
// uses, with the head at the pose naokick --auto stands with. The target is still given.
// See docs/experiments.md.

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <opencv2/core.hpp>
#include <optional>
#include <string>

#include "naokick/vision/dms_config.hpp"
#include "naokick/vision/dms_dataset.hpp"
#include "naokick/vision/dms_placer.hpp"
#include "naokick/vision/perception.hpp"
#include "naokick/vision/scene_renderer.hpp"

namespace naokick::tool {

using HeadPose = vision::HeadAngles;

/// The head pose naokick --auto stands with: DmsConfig::ballLookHeadPose, or the stand
/// posture's head (motion.yaml) when that network takes the head pose as an input.
HeadPose autoKickHeadPose(const vision::DmsConfig& dms, const vision::DmsGeometry& geometry);

/// The render noise's seed of one trial: a mix of the experiment's seed and the trial's index,
/// so that trials differ and the same (seed, index) gives the same frame. A sweep's settings
/// share it, as they share the placement errors.
std::uint64_t dmsFrameSeed(std::uint64_t experimentSeed, int trialIndex);

/// One estimate. reason "ok" with the ball placed; otherwise a failed trial's reason
/// ("dms-no-network", "dms-ball-not-found", "dms-ball-at-border") and its message.
struct DmsEstimate {
  std::string reason = "ok";
  std::string message;
  Eigen::Vector2d ballM = Eigen::Vector2d::Zero();  // the DMS's ground point in {R}
  vision::Pixel pixel;                              // the detected ball centre
  std::string network;                              // the network that placed it
  cv::Mat yuyv;                                     // the rendered frame (empty without one)
  bool ok() const { return reason == "ok"; }
};

class DmsBallEstimator {
 public:
  /// Loads nao_v6, joints, motion, camera and dms.yaml and the ball networks' weights from
  /// `configDir`. The head at autoKickHeadPose, or at `head` (tests: a pose no network
  /// serves). Throws config::ConfigError.
  explicit DmsBallEstimator(const std::filesystem::path& configDir,
                            std::optional<HeadPose> head = std::nullopt);

  /// Renders the bottom camera frame of the ball at `ballR` (its ground point in {R}) with the
  /// renderer's default noise and `seed`, and places what the detector finds. Never throws for
  /// a ball it cannot see.
  DmsEstimate estimate(const Eigen::Vector2d& ballR, std::uint64_t seed) const;

  const HeadPose& head() const { return head_; }

 private:
  vision::DmsGeometry geometry_;
  vision::DmsConfig dms_;
  HeadPose head_;
  vision::DmsPlacer placer_;
  vision::Perception perception_;  // holds a reference to placer_
  vision::SceneRenderer renderer_;
};

/// The frame as a BGR PNG (for the trial's folder). Throws std::runtime_error when it cannot.
void writeDmsFramePng(const DmsEstimate& estimate, const std::string& path);

}  // namespace naokick::tool

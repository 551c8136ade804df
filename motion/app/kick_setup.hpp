#pragma once
// Plans the kick asked for on the command line, before the loop starts: planning takes tens
// of milliseconds, far more than a tick, so it never runs inside one.

#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "naokick/kick/kick_config.hpp"
#include "naokick/kick/kick_request.hpp"
#include "naokick/motion/joint_trajectory.hpp"
#include "naokick/motion/motion_config.hpp"

namespace naokick::app {

struct KickArguments {
  std::string ball;    // "x,y" in {R}
  std::string target;  // "x,y" in {R}
  std::string goal;    // "x1,y1,x2,y2": the two posts in {R}
  bool requested() const { return !ball.empty(); }
};

struct PlannedKick {
  std::unique_ptr<motion::JointTrajectory> trajectory;  // null when refused
  nlohmann::json summary;  // the plan or the refusal, for people and the report
  std::string text;        // one paragraph for the terminal
};

/// Throws std::invalid_argument (bad numbers) or config::ConfigError (kick.yaml). Not real-time.
PlannedKick planRequestedKick(const KickArguments& args, const motion::MotionConfig& motion,
                              const std::string& configDir);

/// Plans one request whose ball and target are already in {R} (from the command line or the
/// DMS). Not real-time: tens to hundreds of milliseconds.
PlannedKick planKickRequest(const kick::KickRequest& request, const motion::MotionConfig& motion,
                            const kick::KickConfig& config);

}  // namespace naokick::app

#pragma once
// Plans a kick outside the tick (tens to hundreds of milliseconds, far more than a tick): the
// one asked for on the command line before the loop starts, and --auto's from the DMS's percept
// in the vision thread.

#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "naokick/kick/kick_body.hpp"
#include "naokick/kick/kick_config.hpp"
#include "naokick/kick/kick_request.hpp"
#include "naokick/model/joint_trajectory.hpp"

namespace naokick::app {

struct PlannedKick {
  std::unique_ptr<model::JointTrajectory> trajectory;  // null when refused
  nlohmann::json summary;  // kick::planSummary: the plan or the refusal, for the report
  std::string text;        // kick::planText: one paragraph for the terminal
};

/// Plans one request whose ball and target are in {R}. Not real-time safe.
PlannedKick planKickRequest(const kick::KickRequest& request, const kick::KickBody& body,
                            const kick::KickConfig& config);

}  // namespace naokick::app

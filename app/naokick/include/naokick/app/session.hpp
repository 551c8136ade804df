#pragma once
// One run of naokick: configured from its command line (every config file loaded and checked,
// the kick planned, the DMS loaded, the frame log opened — nothing moves yet), run against
// LoLA until the module is done, then reported.

#include <atomic>
#include <chrono>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "naokick/app/auto_kick.hpp"
#include "naokick/app/command_line.hpp"
#include "naokick/app/event_log.hpp"
#include "naokick/app/kick_setup.hpp"
#include "naokick/app/naokick_config.hpp"
#include "naokick/app/realtime_setup.hpp"
#include "naokick/app/run_loop.hpp"
#include "naokick/lola/client.hpp"
#include "naokick/lola/frame_log.hpp"
#include "naokick/motion/motion_module.hpp"

namespace naokick::app {

/// LoLA's first valid frame, which names the robot (RobotConfig), and when it came.
struct FirstFrame {
  lola::SensorFrame frame;
  std::chrono::steady_clock::time_point receivedAt;
};

class Session {
 public:
  /// Configure. Throws config::ConfigError (naming file and key), std::invalid_argument (a bad
  /// option or number) or std::runtime_error (the frame log cannot be written).
  Session(const CommandLine& cl, const config::ConfigDir& dir);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  /// Starts --auto's vision thread (before LoLA's first frame, so that it does not delay the
  /// first answer); stopped when the session ends.
  void startVision();
  /// Runs the loop until the module is done. The process's real-time set-up is the caller's,
  /// done before LoLA's first frame (`steps`, for the report).
  void run(lola::Client& client, EventLog& events, const std::atomic<bool>& stop,
           const FirstFrame* first, std::vector<RealtimeStep> steps);

  /// After run(): the one line for the terminal, the JSON report, the process's exit code.
  std::string summaryLine(const lola::ClientStats& cs) const;
  nlohmann::json report(const lola::ClientStats& cs) const;
  int exitCode() const { return report_.reason == ExitReason::Finished ? 0 : 1; }
  const NaokickConfig& config() const { return *config_; }

 private:
  const CommandLine& cl_;
  std::unique_ptr<NaokickConfig> config_;
  PlannedKick kick_;
  walk::WalkPlan walk_;                                // --walk: planned before anything moves
  std::unique_ptr<model::JointTrajectory> kickAgain_;  // --kicks: the copy played every other time
  std::unique_ptr<AutoKick> vision_;
  std::unique_ptr<Approach> approach_;      // --approach with a ball out of reach
  std::unique_ptr<WalkSteering> steering_;  // --walk-random
  std::unique_ptr<lola::FrameLogWriter> recorder_;
  std::unique_ptr<motion::MotionModule> module_;
  walk::LegOdometry odometry_{config_->robot.model};  // from the first frame on
  LoopReport report_;
  std::optional<lola::RecorderCounts> recorded_;  // what --record took, once the run is over
  std::vector<RealtimeStep> realtimeSteps_;
};

/// Waits for LoLA's first valid frame, or nothing once `stop` is set. Not real-time safe (it
/// waits); the loop answers the frame if it is still fresh.
std::optional<FirstFrame> waitForFirstFrame(lola::Client& client, const std::atomic<bool>& stop);

/// The body and head ids a frame reports.
config::RobotIds robotIds(const lola::SensorFrame& frame);

}  // namespace naokick::app

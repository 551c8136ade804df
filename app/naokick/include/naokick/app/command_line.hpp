#pragma once
// naokick's command line: what a person asks of one run, read and checked before anything else.

#include <cstdint>
#include <optional>
#include <string>

#include "naokick/app/auto_kick.hpp"
#include "naokick/app/naokick_config.hpp"
#include "naokick/kick/plan_summary.hpp"

namespace naokick::app {

struct CommandLine {
  std::string socketPath = "/tmp/robocup";
  std::string configDir;
  std::string recordPath;  // frame log of every sensor and actuator frame
  std::string reportPath;  // the run's report as JSON
  bool stand = false;      // stand at once instead of waiting for the chest button
  bool once = false;       // after standing (and the kick) sit down and exit
  std::uint64_t maxFrames = 0;
  kick::KickRequestText kick;  // --kick-ball with --kick-target or --kick-goal
  std::uint64_t kicks = 1;     // --kicks: play it this many times, standing between them
  bool approach = false;       // --approach: a ball out of reach is walked to, then kicked
  bool autoKick = false;       // --auto: the paper's flow
  std::string walk;            // --walk vx,vy,ω: walk at this velocity …
  double walkForS = 3.0;       // … --for this long, then stand
  bool walkForGiven = false;
  std::optional<std::uint64_t> walkRandomSeed;  // --walk-random: velocities changed on the way
  double walkRandomShare = 0.8;                 // … inside this share of the limits' ellipse
  std::string walkChanges;                      // --walk-changes "T:vx,vy,ω;…"
  std::string walkTo;  // --walk-to x,y,θ: walk to this pose in {R} (m, m, deg)
  AutoKickOptions autoOptions;
  bool noRealtime = false;
  std::optional<int> realtimePriority;
  std::optional<int> motionCpu;
  std::optional<int> overrunBudgetUs;

  bool kickRequested() const { return !kick.ball.empty(); }
  bool walkRequested() const { return !walk.empty() || !walkTo.empty(); }
  bool steeredWalkRequested() const { return walkRandomSeed.has_value() || !walkChanges.empty(); }
};

/// Reads and checks argv. Returns the code to exit with (0 after --help, 2 for a bad command
/// line, with the reason printed), or nothing to go on.
std::optional<int> parseCommandLine(int argc, char** argv, CommandLine& out);

/// The command line's say over the config: real-time priority, CPU, overrun budget,
/// --no-realtime, and --auto's head pose.
void applyCommandLine(const CommandLine& cl, NaokickConfig& config);

}  // namespace naokick::app

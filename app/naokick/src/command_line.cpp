#include "naokick/app/command_line.hpp"

#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <algorithm>

#include "naokick/config/config_dir.hpp"
#include "naokick/config/number_list.hpp"

namespace naokick::app {
namespace {

/// `count` finite numbers, checked when the command line is read, not later mid-run.
CLI::Validator numberList(std::size_t count, const char* what) {
  return CLI::Validator(
      [count, what](std::string& text) -> std::string {
        try {
          (void)config::parseNumberList(text, count, what);
        } catch (const config::NumberListError& e) {
          return e.what();
        }
        return std::string();
      },
      "X,Y,...");
}

/// Digits only: for an unsigned count, where "-1" would wrap to 2^64 − 1.
CLI::Validator wholeNonNegative() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        if (!text.empty() && text.find_first_not_of("0123456789") == std::string::npos) return {};
        return "'" + text + "' is not a whole number ≥ 0";
      },
      "UINT");
}

struct KickOptions {
  CLI::Option* ball;
  CLI::Option* target;
  CLI::Option* goal;
  CLI::Option* distance;
  CLI::Option* autoFlag;
  CLI::Option* camera;
  CLI::Option* images;
};

void addRunOptions(CLI::App& cli, CommandLine& o) {
  cli.add_option("--lola", o.socketPath, "LoLA socket path")->capture_default_str();
  cli.add_option("--config", o.configDir, "folder with the YAML config files")
      ->capture_default_str();
  cli.add_flag("--stand", o.stand, "stand up at once instead of waiting for a chest-button press");
  cli.add_option("--record", o.recordPath,
                 "record every sensor and actuator frame to this frame log");
  cli.add_option("--report", o.reportPath, "write the run's report as JSON here");
  cli.add_option("--max-frames", o.maxFrames, "sit down and exit after this many frames (0: never)")
      ->check(wholeNonNegative());
  cli.add_flag("--once", o.once, "after standing (and the kick, if any) sit down and exit");
}

KickOptions addKickOptions(CLI::App& cli, CommandLine& o) {
  KickOptions k{};
  k.ball =
      cli.add_option("--kick-ball", o.kick.ball, "kick the ball at x,y in {R} (m) once standing")
          ->check(numberList(2, "x,y in m"));
  k.target = cli.add_option("--kick-target", o.kick.target, "toward the target x,y in {R} (m)")
                 ->check(numberList(2, "x,y in m"));
  k.goal = cli.add_option(
                  "--kick-goal", o.kick.goal,
                  "toward the goal with posts x1,y1,x2,y2 in {R} (m), target by the paper's rule")
               ->check(numberList(4, "x1,y1,x2,y2 in m"));
  k.target->excludes(k.goal);
  k.distance = cli.add_option("--kick-distance", o.kick.distance,
                              "a pass: the ball to stop this far along K (m), by kick.yaml's "
                              "ball model; without it the fastest kick")
                   ->check(numberList(1, "metres"));
  cli.add_option("--kicks", o.kicks,
                 "with --kick-ball: play the kick this many times, standing between them (a soak)")
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{100000}));
  k.autoFlag = cli.add_flag(
      "--auto", o.autoKick,
      "the paper's flow: stand with the head at the DMS pose, find ball and goal in the camera "
      "images, place them with the DMS, plan and kick (or report the offset to walk)");
  AutoKickOptions& a = o.autoOptions;
  k.camera = cli.add_option("--camera", a.bottomCamera, "--auto: bottom camera V4L2 device");
  k.images = cli.add_option("--images", a.bottomImages,
                            "--auto: bottom camera images (a 640×480 image or a folder of them)");
  cli.add_option("--top-camera", a.topCamera, "--auto: top camera V4L2 device (the goal)");
  cli.add_option("--top-images", a.topImages, "--auto: top camera images (the goal)");
  k.camera->excludes(k.images);
  k.ball->excludes(k.autoFlag);
  auto* walk = cli.add_option("--walk", o.walk,
                              "walk at vx,vy,ω (m/s forward, m/s left, rad/s left) once standing, "
                              "then stand again (walk.yaml's limits)")
                   ->check(numberList(3, "vx,vy,ω in m/s and rad/s"));
  auto* forS = cli.add_option("--for", o.walkForS,
                              "with --walk: seconds at that velocity, ramps included (longer than "
                              "walk.yaml's limits.longest_walk_s: renewed as it goes); with "
                              "--walk-random: the whole walk's")
                   ->check(CLI::Range(0.1, 3600.0));
  auto* random = cli.add_option("--walk-random", o.walkRandomSeed,
                                "walk --for seconds at seeded random velocities, a new one every "
                                "2-5 s inside --walk-share of walk.yaml's limits' ellipse, changed "
                                "while walking");
  cli.add_option("--walk-share", o.walkRandomShare,
                 "with --walk-random: the share of the limits' ellipse the velocities lie in")
      ->capture_default_str()
      ->check(CLI::Range(0.05, 1.0))
      ->needs(random);
  auto* changes = cli.add_option("--walk-changes", o.walkChanges,
                                 "walk --for seconds changing velocity on the way: 'T:vx,vy,ω;…' "
                                 "(s from the walk's start, the first at 0; m/s, m/s, rad/s)");
  forS->each([&o](const std::string&) { o.walkForGiven = true; });
  auto* walkTo = cli.add_option("--walk-to", o.walkTo,
                                "walk to x,y,θ in {R} (m, m, degrees) once standing, then stand")
                     ->check(numberList(3, "x,y in m and θ in degrees"));
  cli.add_flag("--approach", o.approach,
               "with --kick-ball: a ball out of the kick's reach is walked to (the planner's "
               "step), then kicked from where the odometry puts it")
      ->needs(k.ball);
  walk->excludes(k.ball)->excludes(k.autoFlag)->excludes(walkTo);
  walkTo->excludes(k.ball)->excludes(k.autoFlag);
  random->excludes(k.ball)->excludes(k.autoFlag)->excludes(walk)->excludes(walkTo);
  changes->excludes(k.ball)
      ->excludes(k.autoFlag)
      ->excludes(walk)
      ->excludes(walkTo)
      ->excludes(random);
  return k;
}

template <typename T>
void optionalInt(CLI::App& cli, const char* name, std::optional<int>& out, const char* help,
                 T check) {
  cli.add_option_function<int>(
         name, [&out](const int& v) { out = v; }, help)
      ->check(check);
}

void addRealtimeOptions(CLI::App& cli, CommandLine& o) {
  optionalInt(cli, "--realtime-priority", o.realtimePriority,
              "SCHED_FIFO priority of the motion thread, 0 for SCHED_OTHER (default: "
              "realtime.motion_priority in realtime.yaml)",
              CLI::Range(0, 99));
  optionalInt(cli, "--cpu", o.motionCpu,
              "pin the motion thread to this CPU, -1 for any (default: realtime.motion_cpu in "
              "realtime.yaml)",
              CLI::Range(-1, 1023));
  auto* off =
      cli.add_flag("--no-realtime", o.noRealtime,
                   "skip the real-time set-up (SCHED_FIFO, mlockall, stack, affinity) altogether");
  off->excludes("--realtime-priority");
  optionalInt(cli, "--overrun-budget-us", o.overrunBudgetUs,
              "count a tick longer than this as an overrun (default: realtime.overrun_budget_us "
              "in realtime.yaml)",
              CLI::Range(1, 12000));
}

/// What CLI11's own checks cannot say: which options need which.
std::optional<std::string> misuse(const CommandLine& o) {
  const bool ball = !o.kick.ball.empty();
  const bool target = !o.kick.target.empty() || !o.kick.goal.empty();
  if (ball && !target) return "--kick-ball needs --kick-target or --kick-goal";
  if (o.walkForGiven && o.walk.empty() && !o.steeredWalkRequested())
    return "--for needs --walk, --walk-random or --walk-changes";
  if (o.kicks > 1 && !ball) return "--kicks needs --kick-ball";
  if (!o.kick.distance.empty() && !ball) return "--kick-distance needs --kick-ball";
  if (!o.autoKick && !ball && target)
    return "--kick-target and --kick-goal need --kick-ball or --auto";
  const AutoKickOptions& a = o.autoOptions;
  if (!o.autoKick && !o.approach && (!a.bottomCamera.empty() || !a.bottomImages.empty()))
    return "--camera and --images belong to --auto or --approach";
  return std::nullopt;
}

}  // namespace

std::optional<int> parseCommandLine(int argc, char** argv, CommandLine& out) {
  CLI::App cli{"naokick: NAOqi-free motion module for the NAO v6 (talks to LoLA)"};
  out.configDir = config::defaultConfigDir().string();
  addRunOptions(cli, out);
  addKickOptions(cli, out);
  addRealtimeOptions(cli, out);
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = cli.exit(e);  // prints the help or the error
    return code == 0 ? 0 : 2;      // CLI11's own codes (105, ...) would say nothing more
  }
  if (const auto why = misuse(out)) {
    spdlog::error("{}", *why);
    return 2;
  }
  out.autoOptions.target.target = out.kick.target;
  out.autoOptions.target.goal = out.kick.goal;
  return std::nullopt;
}

void applyCommandLine(const CommandLine& cl, NaokickConfig& config) {
  RealtimeConfig& rt = config.realtime;
  if (cl.realtimePriority) {
    rt.motionPriority = *cl.realtimePriority;
    rt.visionPriority = std::max(std::min(rt.visionPriority, *cl.realtimePriority - 1), 0);
  }
  if (cl.motionCpu) rt.motionCpu = *cl.motionCpu;
  if (cl.overrunBudgetUs) rt.overrunBudgetUs = *cl.overrunBudgetUs;
  if (cl.noRealtime) turnOffRealtime(rt);
  const bool approachCamera =
      cl.approach && (!cl.autoOptions.bottomImages.empty() || !cl.autoOptions.bottomCamera.empty());
  if (cl.autoKick || approachCamera) lookAtTheBall(config);
}

}  // namespace naokick::app

// naokick: the motion module. Connects to LoLA, stays limp until told to stand (chest button
// or --stand), stands up, and sits down again on a second press or SIGINT/SIGTERM before it
// exits. See README.md.

#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <csignal>
#include <fstream>
#include <nlohmann/json.hpp>

#include "auto_kick.hpp"
#include "event_log.hpp"
#include "kick_setup.hpp"
#include "naokick/config/joint_limits.hpp"
#include "naokick/motion/motion_config.hpp"
#include "naokick/vision/dms_config.hpp"
#include "realtime_setup.hpp"
#include "run_loop.hpp"

namespace {

std::atomic<bool> gStop{false};
extern "C" void onSignal(int) { gStop.store(true); }

nlohmann::json histogramJson(const naokick::motion::LatencyHistogram& h) {
  return {{"count", h.count()},          {"p50", h.percentile(0.5)}, {"p99", h.percentile(0.99)},
          {"p999", h.percentile(0.999)}, {"max", h.max()},           {"mean", h.mean()}};
}

std::string_view reasonName(naokick::app::ExitReason r) {
  switch (r) {
    case naokick::app::ExitReason::Finished:
      return "finished";
    case naokick::app::ExitReason::LostLoLAWhileStopping:
      return "lost-lola-while-stopping";
    case naokick::app::ExitReason::EncodeFailed:
      return "encode-failed";
  }
  return "?";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace naokick;
  CLI::App cli{"naokick: NAOqi-free motion module for the NAO v6 (talks to LoLA)"};
  std::string socketPath = "/tmp/robocup";
  std::string configDir = config::defaultConfigDir().string();
  std::string recordPath;
  std::string reportPath;
  bool stand = false;
  std::uint64_t maxFrames = 0;
  app::KickArguments kickArgs;
  bool once = false;
  cli.add_option("--lola", socketPath, "LoLA socket path")->capture_default_str();
  cli.add_option("--config", configDir, "folder with joints.yaml and motion.yaml")
      ->capture_default_str();
  cli.add_flag("--stand", stand, "stand up at once instead of waiting for a chest-button press");
  cli.add_option("--record", recordPath,
                 "record every sensor and actuator frame to this frame log");
  cli.add_option("--report", reportPath, "write the run's report as JSON here");
  cli.add_option("--max-frames", maxFrames, "sit down and exit after this many frames (0: never)");
  auto* kickBall =
      cli.add_option("--kick-ball", kickArgs.ball, "kick the ball at x,y in {R} (m) once standing");
  auto* kickTarget =
      cli.add_option("--kick-target", kickArgs.target, "toward the target x,y in {R} (m)");
  auto* kickGoal = cli.add_option(
      "--kick-goal", kickArgs.goal,
      "toward the goal with posts x1,y1,x2,y2 in {R} (m), target by the paper's rule");
  kickTarget->excludes(kickGoal);
  cli.add_flag("--once", once, "after standing (and the kick, if any) sit down and exit");
  bool autoKick = false;
  app::AutoKickOptions autoOptions;
  auto* autoFlag = cli.add_flag(
      "--auto", autoKick,
      "the paper's flow: stand with the head at the DMS pose, find ball and goal in the camera "
      "images, place them with the DMS, plan and kick (or report the offset to walk)");
  auto* camera =
      cli.add_option("--camera", autoOptions.bottomCamera, "--auto: bottom camera V4L2 device");
  auto* images =
      cli.add_option("--images", autoOptions.bottomImages,
                     "--auto: bottom camera images (a 640×480 image or a folder of them)");
  cli.add_option("--top-camera", autoOptions.topCamera,
                 "--auto: top camera V4L2 device (the goal)");
  cli.add_option("--top-images", autoOptions.topImages, "--auto: top camera images (the goal)");
  camera->excludes(images);
  kickBall->excludes(autoFlag);
  int realtimePriority = -1;
  int motionCpu = -2;
  bool noRealtime = false;
  auto* priorityOption =
      cli.add_option("--realtime-priority", realtimePriority,
                     "SCHED_FIFO priority of the motion thread, 0 for SCHED_OTHER (default: "
                     "realtime.motion_priority in motion.yaml)")
          ->check(CLI::Range(0, 99));
  auto* cpuOption = cli.add_option("--cpu", motionCpu,
                                   "pin the motion thread to this CPU, -1 for any (default: "
                                   "realtime.motion_cpu in motion.yaml)")
                        ->check(CLI::Range(-1, 1023));
  auto* noRealtimeFlag =
      cli.add_flag("--no-realtime", noRealtime,
                   "skip the real-time set-up (SCHED_FIFO, mlockall, stack, affinity) altogether");
  noRealtimeFlag->excludes(priorityOption);
  int overrunBudgetUs = 0;
  auto* budgetOption = cli.add_option("--overrun-budget-us", overrunBudgetUs,
                                      "count a tick longer than this as an overrun (default: "
                                      "realtime.overrun_budget_us in motion.yaml)")
                           ->check(CLI::Range(1, 12000));
  CLI11_PARSE(cli, argc, argv);
  app::nameThread("naokick");  // launched through the bundle's loader the name would be ld-linux's
  if (kickBall->count() > 0 && kickTarget->count() == 0 && kickGoal->count() == 0) {
    spdlog::error("--kick-ball needs --kick-target or --kick-goal");
    return 2;
  }
  if (!autoKick && kickBall->count() == 0 && (kickTarget->count() > 0 || kickGoal->count() > 0)) {
    spdlog::error("--kick-target and --kick-goal need --kick-ball or --auto");
    return 2;
  }
  if (!autoKick && (camera->count() > 0 || images->count() > 0)) {
    spdlog::error("--camera and --images belong to --auto");
    return 2;
  }

  // Configure: every config error is found before any stiffness is set.
  motion::MotionConfig cfg;
  try {
    cfg = motion::loadMotionConfig(configDir);
  } catch (const std::exception& e) {
    spdlog::error("config: {}", e.what());
    return 2;
  }
  if (priorityOption->count() > 0) {
    cfg.realtime.motionPriority = realtimePriority;
    cfg.realtime.visionPriority = std::min(cfg.realtime.visionPriority, realtimePriority - 1);
    cfg.realtime.visionPriority = std::max(cfg.realtime.visionPriority, 0);
  }
  if (cpuOption->count() > 0) cfg.realtime.motionCpu = motionCpu;
  if (budgetOption->count() > 0) cfg.realtime.overrunBudgetUs = overrunBudgetUs;
  if (noRealtime) {
    cfg.realtime.motionPriority = 0;
    cfg.realtime.visionPriority = 0;
    cfg.realtime.motionCpu = -1;
    cfg.realtime.lockMemory = false;
    cfg.realtime.prefaultStackKib = 0;
  }

  // --auto: the robot stands with its head at the pose the ball's DMS network was trained for.
  std::unique_ptr<app::AutoKick> vision;
  if (autoKick) {
    try {
      const vision::DmsConfig dms =
          vision::loadDmsConfig(std::filesystem::path(configDir) / "dms.yaml");
      if (const auto head = dms.ballLookHeadPose()) {
        cfg.stand.postureRad[lola::index(lola::Joint::HeadYaw)] = head->yawRad;
        cfg.stand.postureRad[lola::index(lola::Joint::HeadPitch)] = head->pitchRad;
      }
      autoOptions.target.target = kickArgs.target;
      autoOptions.target.goal = kickArgs.goal;
      vision = std::make_unique<app::AutoKick>(autoOptions, cfg, dms, configDir);
    } catch (const std::exception& e) {
      spdlog::error("auto: {}", e.what());
      return 2;
    }
  }

  // Plan the kick before anything moves: a refused plan is reported and the robot just stands.
  app::PlannedKick kick;
  if (kickArgs.requested()) {
    try {
      kick = app::planRequestedKick(kickArgs, cfg, configDir);
    } catch (const std::exception& e) {
      spdlog::error("kick: {}", e.what());
      return 2;
    }
    spdlog::info("{}", kick.text);
  }

  std::unique_ptr<lola::FrameLogWriter> recorder;
  if (!recordPath.empty()) {
    try {
      recorder = std::make_unique<lola::FrameLogWriter>(recordPath);
    } catch (const std::exception& e) {
      spdlog::error("{}", e.what());
      return 2;
    }
  }

  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  std::signal(SIGPIPE, SIG_IGN);  // a closed socket is an error code, not a death

  auto module = std::make_unique<motion::MotionModule>(cfg);
  if (kick.trajectory && !module->joinsStand(*kick.trajectory)) {
    spdlog::error(
        "kick: the planned trajectory does not start and end on the stand posture; not played");
    kick.trajectory.reset();
  }
  auto report = std::make_unique<app::LoopReport>();
  std::vector<app::RealtimeStep> realtimeSteps;
  lola::Client client(socketPath);
  spdlog::info("naokick: waiting for LoLA at {} (stiffness 0 until {})", socketPath,
               stand ? "connected" : "the chest button is pressed");
  {
    app::EventLog events;
    app::LoopOptions options;
    options.standAtStart = stand;
    options.recorder = recorder.get();
    options.stop = &gStop;
    options.maxFrames = maxFrames;
    options.kick = kick.trajectory.get();
    options.once = once;
    options.autoKick = vision.get();
    options.overrunBudgetUs = static_cast<std::uint64_t>(cfg.realtime.overrunBudgetUs);
    if (vision) vision->start();
    // After the logging and vision threads exist, so that they do not inherit SCHED_FIFO.
    realtimeSteps = app::setUpMotionThread(cfg.realtime);
    app::logSteps(realtimeSteps);
    app::runLoop(client, *module, events, options, *report);
    if (vision) vision->stop();
  }
  recorder.reset();  // flushes

  const lola::ClientStats cs = client.stats();
  const auto& stiff = module->lastCommand().stiffness;
  const float maxStiffness = *std::max_element(stiff.begin(), stiff.end());
  const auto& sc = module->safety().counters();
  spdlog::info(
      "naokick: {} frames answered, {} faulty, {} dropped as stale, {} connects, tick p50 {} us "
      "p99 {} us max {} us, {} overruns (> {} us), final state {}, final max stiffness {:.3f}, "
      "exit: {}",
      report->framesAnswered, report->faultyFrames, cs.reader.dropped, cs.connects,
      report->tickMicros.percentile(0.5), report->tickMicros.percentile(0.99),
      report->tickMicros.max(), report->overruns, cfg.realtime.overrunBudgetUs,
      motion::stateName(module->state()), maxStiffness, reasonName(report->reason));

  if (!reportPath.empty()) {
    nlohmann::json j = {
        {"frames_answered", report->framesAnswered},
        {"faulty_frames", report->faultyFrames},
        {"send_failures", report->sendFailures},
        {"stale_frames_dropped", cs.reader.dropped},
        {"resyncs", cs.reader.resyncs},
        {"connects", cs.connects},
        {"disconnects", cs.disconnects},
        {"tick_us", histogramJson(report->tickMicros)},
        {"overruns",
         {{"count", report->overruns},
          {"budget_us", cfg.realtime.overrunBudgetUs},
          {"worst_us", report->worstTickUs}}},
        {"realtime", app::stepsJson(realtimeSteps)},
        {"final_state", motion::stateName(module->state())},
        {"final_max_stiffness", maxStiffness},
        {"safety",
         {{"clamped", sc.clamped},
          {"rate_limited", sc.rateLimited},
          {"non_finite", sc.nonFinite},
          {"stiffness_limited", sc.stiffnessLimited}}},
        {"exit", reasonName(report->reason)},
        {"kicks_played", module->playsCompleted()},
    };
    if (kickArgs.requested()) j["kick"] = kick.summary;
    if (vision) j["auto"] = vision->summary();
    std::ofstream(reportPath) << j.dump(2) << "\n";
  }
  return report->reason == app::ExitReason::Finished ? 0 : 1;
}

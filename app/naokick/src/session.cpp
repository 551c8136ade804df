#include "naokick/app/session.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <numbers>
#include <stdexcept>
#include <string>

namespace naokick::app {
namespace {

nlohmann::json histogramJson(const motion::LatencyHistogram& h) {
  return {{"count", h.count()},          {"p50", h.percentile(0.5)}, {"p99", h.percentile(0.99)},
          {"p999", h.percentile(0.999)}, {"max", h.max()},           {"mean", h.mean()}};
}

nlohmann::json configJson(const config::ConfigDir& dir) {
  nlohmann::json overrides = nlohmann::json::array();
  for (const auto& o : dir.overrides()) overrides.push_back(o.string());
  return {{"dir", dir.defaults().string()}, {"overrides", overrides}};
}

/// What the module judged and stopped by itself (docs/safety.md): implausible frames by field,
/// the robot's limits, falls, motion deadlines, the first safety stop.
nlohmann::json motionSafetyJson(const motion::MotionModule& m) {
  const motion::MotionStats& st = m.stats();
  nlohmann::json byField = nlohmann::json::object();
  for (std::size_t f = 1; f < motion::kImplausibleFieldCount; ++f) {
    const auto field = static_cast<motion::ImplausibleField>(f);
    byField[std::string(motion::implausibleFieldName(field))] = st.implausibleByField[f];
  }
  const motion::PlausibilityFault& last = st.lastImplausible;
  nlohmann::json lastJson = {{"field", motion::implausibleFieldName(last.field)},
                             {"value", last.value}};
  lastJson["joint"] = last.joint >= 0
                          ? nlohmann::json(lola::kJointNames[static_cast<std::size_t>(last.joint)])
                          : nlohmann::json(nullptr);
  const motion::RobotLimitCounters& rl = m.robotLimits().counters();
  nlohmann::json limits = {{"temperature_warnings", rl.temperatureWarnings},
                           {"temperature_critical", rl.temperatureCritical},
                           {"battery_warnings", rl.batteryWarnings},
                           {"battery_critical", rl.batteryCritical},
                           {"hottest_c", rl.hottestC},
                           {"lowest_charge", rl.lowestCharge}};
  limits["hottest_joint"] =
      rl.hottestJoint >= 0
          ? nlohmann::json(lola::kJointNames[static_cast<std::size_t>(rl.hottestJoint)])
          : nlohmann::json(nullptr);
  return {{"implausible_frames", st.implausibleFrames},
          {"implausible_by_field", byField},
          {"last_implausible", lastJson},
          {"robot_limits", limits},
          {"falls", st.falls},
          {"deadline_faults", st.deadlineFaults},
          {"safety_stop", motion::safetyStopName(st.stop)}};
}

/// Plans the kick asked for on the command line before anything moves: a refused plan is
/// reported and the robot just stands.
PlannedKick plannedKick(const CommandLine& cl, const NaokickConfig& c) {
  if (!cl.kickRequested()) return {};
  const kick::KickRequest request = kick::parseKickRequest(c.kick, cl.kick, "--kick-");
  PlannedKick k = planKickRequest(request, c.kickBody(), c.kick);
  spdlog::info("{}", k.text);
  return k;
}

/// Plans the walk asked for on the command line before anything moves: a refused plan is
/// reported and the robot just stands.
walk::WalkPlan plannedWalk(const CommandLine& cl, const NaokickConfig& c) {
  if (!cl.walkRequested()) return {};
  walk::WalkPlan w =
      walk::planWalk(c.walkBody(), c.walk,
                     walk::parseWalkRequest(cl.walk, cl.walkForS, cl.walkTo, "--walk (vx,vy,ω)",
                                            "--walk-to (x,y,θ)"));
  if (w.accepted) {
    const walk::GroundPose o = w.odometry();
    spdlog::info("walk: {} steps in {:.2f} s, planned odometry ({:.3f} m, {:.3f} m, {:.1f} deg)",
                 w.footsteps.steps.size(), w.diagnostics.durationS, o.x, o.y,
                 o.yaw * 180.0 / std::numbers::pi);
  } else {
    spdlog::error("{}; standing instead", w.message);
  }
  return w;
}

/// A walk for longer than one plan holds (walk.yaml limits.longest_walk_s) is renewed at its
/// velocity as it goes; --walk-random changes it every few seconds, --walk-changes as written.
std::unique_ptr<WalkSteering> steeredWalk(const CommandLine& cl, const NaokickConfig& c) {
  if (cl.walkRandomSeed) {
    return std::make_unique<WalkSteering>(
        c, walk::randomVelocityChanges(*cl.walkRandomSeed, cl.walkForS, c.walk, cl.walkRandomShare),
        cl.walkForS);
  }
  if (!cl.walkChanges.empty()) {
    return std::make_unique<WalkSteering>(
        c, walk::parseVelocityChanges(cl.walkChanges, "--walk-changes"), cl.walkForS);
  }
  if (cl.walk.empty() || cl.walkForS <= c.walk.longestWalkS) return nullptr;
  const walk::WalkRequest r =
      walk::parseWalkRequest(cl.walk, cl.walkForS, "", "--walk (vx,vy,ω)", "--walk-to (x,y,θ)");
  return std::make_unique<WalkSteering>(
      c, std::vector<walk::VelocityChange>{{0.0, r.vxMps, r.vyMps, r.omegaRadPerS}}, cl.walkForS);
}

/// --approach: a kick refused from here is walked to first (from the stance it is straight).
std::unique_ptr<Approach> plannedApproach(const CommandLine& cl, const NaokickConfig& c,
                                          const PlannedKick& k) {
  if (!cl.approach || k.trajectory) return nullptr;
  return std::make_unique<Approach>(c, kick::parseKickRequest(c.kick, cl.kick, "--kick-"),
                                    cl.autoOptions);
}

}  // namespace

Session::Session(const CommandLine& cl, const config::ConfigDir& dir)
    : cl_(cl), config_(loadNaokickConfig(dir)) {
  applyCommandLine(cl, *config_);
  if (cl.autoKick) vision_ = std::make_unique<AutoKick>(cl.autoOptions, *config_);
  kick_ = plannedKick(cl, *config_);
  steering_ = steeredWalk(cl, *config_);
  if (!steering_) walk_ = plannedWalk(cl, *config_);  // a walk planned whole
  approach_ = plannedApproach(cl, *config_, kick_);
  if (!cl.recordPath.empty()) recorder_ = std::make_unique<lola::FrameLogWriter>(cl.recordPath);
  module_ = std::make_unique<motion::MotionModule>(config_->robot, config_->motion);
  if (kick_.trajectory && !module_->joinsStand(*kick_.trajectory)) {
    spdlog::error(
        "kick: the planned trajectory does not start and end on the stand posture; not played");
    kick_.trajectory.reset();
  }
  if (walk_.trajectory && !module_->joinsStand(*walk_.trajectory)) {
    spdlog::error("walk: the planned trajectory does not start and end on the stand; not played");
    walk_.trajectory.reset();
  }
}

Session::~Session() = default;

void Session::startVision() {
  // The vision thread sets its own policy and CPUs first thing (setUpVisionThread).
  if (vision_) vision_->start();
  if (approach_) approach_->start();
  if (steering_) steering_->start();
}

void Session::run(lola::Client& client, EventLog& events, const std::atomic<bool>& stop,
                  const FirstFrame* first, std::vector<RealtimeStep> steps) {
  realtimeSteps_ = std::move(steps);
  LoopOptions options;
  options.standAtStart = cl_.stand;
  options.recorder = recorder_.get();
  options.stop = &stop;
  options.maxFrames = cl_.maxFrames;
  options.play = walk_.trajectory ? walk_.trajectory.get() : kick_.trajectory.get();
  if (approach_) {
    options.play = approach_->walk();
    options.approach = approach_.get();
  }
  if (steering_) {
    options.play = steering_->walk();
    options.steering = steering_.get();
  }
  options.kicks = cl_.kicks;
  if (kick_.trajectory && cl_.kicks > 1) {
    kickAgain_ = std::make_unique<model::JointTrajectory>(*kick_.trajectory);
    options.kickAgain = kickAgain_.get();
  }
  options.once = cl_.once;
  options.autoKick = vision_.get();
  options.odometry = &odometry_;
  options.overrunBudgetUs = static_cast<std::uint64_t>(config_->realtime.overrunBudgetUs);
  if (first != nullptr) {
    options.firstFrame = &first->frame;
    options.firstFrameAt = first->receivedAt;
  }
  // The sit and the release as configured, and a second more (docs/naokick.md).
  const auto& sit = config_->motion.sit;
  options.stopGrace = std::chrono::milliseconds(
      static_cast<std::int64_t>(1000.0 * (sit.durationS + sit.stiffnessReleaseS + 1.0)));
  runLoop(client, *module_, events, options, report_);
  if (vision_) vision_->stop();
  if (approach_) approach_->stop();
  if (steering_) steering_->stop();
  if (recorder_) recorded_ = recorder_->counts();
  recorder_.reset();  // flushes
}

std::string Session::summaryLine(const lola::ClientStats& cs) const {
  const auto& stiff = module_->lastCommand().stiffness;
  return fmt::format(
      "naokick: {} frames answered, {} faulty, {} dropped as stale, {} connects, {} stalled, tick "
      "p50 {} us "
      "p99 {} us max {} us, {} overruns (> {} us), final state {}, final max stiffness {:.3f}, "
      "fault: {}, exit: {}",
      report_.framesAnswered, report_.faultyFrames, cs.reader.dropped, cs.connects, cs.stalledPeers,
      report_.tickMicros.percentile(0.5), report_.tickMicros.percentile(0.99),
      report_.tickMicros.max(), report_.overruns, config_->realtime.overrunBudgetUs,
      motion::stateName(module_->state()), *std::max_element(stiff.begin(), stiff.end()),
      motion::faultName(module_->fault()), exitReasonName(report_.reason));
}

nlohmann::json Session::report(const lola::ClientStats& cs) const {
  const auto& stiff = module_->lastCommand().stiffness;
  const auto& sc = module_->safety().counters();
  nlohmann::json j = {
      {"frames_answered", report_.framesAnswered},
      {"faulty_frames", report_.faultyFrames},
      {"invalid_frames", cs.reader.invalid},
      {"send_failures", report_.sendFailures},
      {"replies_not_sent", report_.repliesNotSent},
      {"partial_sends", cs.partialSends},
      {"skipped_replies", cs.skippedReplies},
      {"lola_stopped_reading", cs.stalledPeers},
      {"stale_frames_dropped", cs.reader.dropped},
      {"resyncs", cs.reader.resyncs},
      {"skipped_bytes", cs.reader.skippedBytes},
      {"connects", cs.connects},
      {"disconnects", cs.disconnects},
      {"tick_us", histogramJson(report_.tickMicros)},
      {"overruns",
       {{"count", report_.overruns},
        {"budget_us", config_->realtime.overrunBudgetUs},
        {"worst_us", report_.worstTickUs}}},
      {"realtime", stepsJson(realtimeSteps_)},
      {"config", configJson(config_->dir)},
      {"final_state", motion::stateName(module_->state())},
      {"final_max_stiffness", *std::max_element(stiff.begin(), stiff.end())},
      {"safety",
       {{"clamped", sc.clamped},
        {"rate_limited", sc.rateLimited},
        {"non_finite", sc.nonFinite},
        {"stiffness_limited", sc.stiffnessLimited}}},
      {"fault", motion::faultName(module_->fault())},
      {"tick_exceptions", report_.tickExceptions},
      {"exit", exitReasonName(report_.reason)},
      {"kicks_played", module_->playsCompleted()},
      {"motion_safety", motionSafetyJson(*module_)},
  };
  if (recorded_) {
    j["recorded"] = {{"answered", recorded_->sensor[0]},
                     {"stale", recorded_->sensor[1]},
                     {"faulty", recorded_->sensor[2]},
                     {"actuator", recorded_->actuator},
                     {"dropped", recorded_->dropped}};
  }
  if (cl_.kickRequested()) j["kick"] = kick_.summary;
  if (cl_.walkRequested() && !steering_) j["walk"] = walk::walkSummary(walk_);
  j["odometry"] = walk::odometryJson(odometry_.estimate());
  if (vision_) j["auto"] = vision_->summary();
  if (approach_) j["approach"] = approach_->summary();
  if (steering_) {
    j["walk_steering"] = steering_->summary();
    j["walk_steering"]["continuations"]["taken_by_module"] = module_->continuationsTaken();
    j["walk_steering"]["continuations"]["not_joining"] = module_->continuationsNotJoining();
  }
  return j;
}

std::optional<FirstFrame> waitForFirstFrame(lola::Client& client, const std::atomic<bool>& stop) {
  FirstFrame first;
  while (!stop.load(std::memory_order_relaxed)) {
    if (client.receive(first.frame) == lola::ReceiveStatus::Frame) {
      first.receivedAt = std::chrono::steady_clock::now();
      return first;
    }
  }
  return std::nullopt;
}

config::RobotIds robotIds(const lola::SensorFrame& frame) {
  return {std::string(frame.robotConfig[0].view()), std::string(frame.robotConfig[2].view())};
}

}  // namespace naokick::app

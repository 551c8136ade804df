#include "naokick/app/approach.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <numbers>

#include "naokick/app/camera_setup.hpp"
#include "naokick/app/kick_setup.hpp"
#include "naokick/kick/kick_search.hpp"
#include "naokick/lola/cycle.hpp"
#include "naokick/model/forward_kinematics.hpp"
#include "naokick/vision/dms_placer.hpp"
#include "naokick/vision/perception.hpp"

namespace naokick::app {
namespace {

walk::GroundPose inverse(const walk::GroundPose& p) {
  const Eigen::Vector2d t = Eigen::Rotation2Dd(-p.yaw) * Eigen::Vector2d(p.x, p.y);
  return {-t.x(), -t.y(), -p.yaw};
}

/// The torso's ground pose over {R} (the soles' midpoint, their mean heading) at `stand`.
walk::GroundPose torsoOverSoles(const model::RobotModel& model, const model::JointAngles& stand) {
  const auto sole = [&](model::Side s) {
    return walk::groundPoseOf(model::soleInTorso(model, s, model::legAngles(stand, s)));
  };
  const walk::GroundPose l = sole(model::Side::Left);
  const walk::GroundPose r = sole(model::Side::Right);
  return inverse({(l.x + r.x) / 2, (l.y + r.y) / 2, (l.yaw + r.yaw) / 2});
}

walk::WalkPlan planApproachWalk(const NaokickConfig& c, const walk::GroundPose& stance) {
  walk::WalkRequest r;
  r.to = stance;
  walk::WalkPlan w = walk::planWalk(c.walkBody(), c.walk, r);
  const double deg = stance.yaw * 180.0 / std::numbers::pi;
  if (w.accepted) {
    spdlog::info("approach: walking {} steps to ({:+.3f} m, {:+.3f} m, {:+.1f}°)",
                 w.footsteps.steps.size(), stance.x, stance.y, deg);
  } else {
    spdlog::error("approach: the walk to ({:+.3f} m, {:+.3f} m, {:+.1f}°) is refused: {}", stance.x,
                  stance.y, deg, w.message);
  }
  return w;
}

/// A stance farther than this is walked to in legs (turn toward it, walk, then turn) and stopped
/// kFarBackM short of, so that a walk ending 2 cm past its target (docs/walk.md) does not step
/// onto the ball; a nearer one is walked to whole.
constexpr double kFarM = 0.10;
constexpr double kFarBackM = 0.05;
/// Turns smaller than this are left to the walk; the turns on the spot are the accurate ones
/// (docs/walk.md: 131° of 129°), a turn walked with a step in it spun the feet 28° too far.
constexpr double kTurnFirstRad = 10.0 * std::numbers::pi / 180.0;
/// The kick is planned once the odometry puts the ball this near the stance's spot and the robot
/// faces the target this well: the kick planner accepts balls farther out, but the physics body
/// falls kicking a ball 0.19 m ahead.
constexpr double kSpotToleranceM = 0.02;
constexpr double kHeadingToleranceRad = 5.0 * std::numbers::pi / 180.0;

nlohmann::json poseJson(const walk::GroundPose& p) {
  return {p.x, p.y, p.yaw * 180.0 / std::numbers::pi};
}

}  // namespace

walk::GroundPose stanceFor(const kick::KickRequest& request, double backM) {
  const Eigen::Vector2d ball = request.ballInRobotM.head<2>();
  const Eigen::Vector2d toTarget = request.targetInRobotM.head<2>() - ball;
  const double heading = std::atan2(toTarget.y(), toTarget.x());
  const Eigen::Vector2d spot =
      kick::tableIIBallSpot(model::Side::Right) + Eigen::Vector2d(backM, 0.0);
  const Eigen::Vector2d at = ball - Eigen::Rotation2Dd(heading) * spot;
  return {at.x(), at.y(), heading};
}

ApproachLeg nextLeg(const kick::KickRequest& here) {
  const walk::GroundPose stance = stanceFor(here, 0.0);
  const double offSpotM =
      (here.ballInRobotM.head<2>() - kick::tableIIBallSpot(model::Side::Right)).norm();
  if (offSpotM <= kSpotToleranceM && std::abs(stance.yaw) <= kHeadingToleranceRad) {
    return {ApproachLeg::Kind::Kick, {}};
  }
  const double distanceM = std::hypot(stance.x, stance.y);
  if (distanceM > kFarM) {
    const double bearing = std::atan2(stance.y, stance.x);
    if (std::abs(bearing) > kTurnFirstRad) return {ApproachLeg::Kind::Walk, {0.0, 0.0, bearing}};
    const walk::GroundPose shortOf = stanceFor(here, kFarBackM);
    return {ApproachLeg::Kind::Walk, {shortOf.x, shortOf.y, 0.0}};
  }
  if (std::abs(stance.yaw) > kTurnFirstRad)
    return {ApproachLeg::Kind::Walk, {0.0, 0.0, stance.yaw}};
  return {ApproachLeg::Kind::Walk, stance};
}

walk::GroundPose frameMoved(const walk::GroundPose& torsoMoved, const walk::GroundPose& torsoInR) {
  return torsoInR.then(torsoMoved).then(inverse(torsoInR));
}

/// The bottom camera and the DMS behind it; used by the planning thread only.
struct Approach::Camera {
  vision::DmsPlacer placer;
  vision::Perception perception;
  std::unique_ptr<vision::CameraSupervisor> bottom;
  cv::Mat frame;
  Camera(const NaokickConfig& c, std::unique_ptr<vision::CameraSupervisor> camera)
      : placer(c.dms), perception(c.cameras, placer), bottom(std::move(camera)) {}
  /// The ball in the first frame grabbed after `afterNs`, or nothing within kFrameWaitS.
  std::optional<vision::PlacedPoint> ballAfter(const ApproachAsk& ask, const std::stop_token& stop);
};

std::optional<vision::PlacedPoint> Approach::Camera::ballAfter(const ApproachAsk& ask,
                                                               const std::stop_token& stop) {
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(Approach::kFrameWaitS);
  while (!stop.stop_requested() && std::chrono::steady_clock::now() < deadline) {
    const auto now = std::chrono::steady_clock::now();
    const bool grabbed = bottom->poll(now, frame);
    if (grabbed && now.time_since_epoch().count() > ask.settledAtNs) {
      return perception.ball(frame, ask.headYawRad, ask.headPitchRad);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return std::nullopt;
}

Approach::Approach(const NaokickConfig& config, const kick::KickRequest& request,
                   const AutoKickOptions& camera)
    : config_(config), request_(request) {
  if (auto bottom =
          cameraSupervisor(camera.bottomCamera, camera.bottomImages, config.capture, "bottom")) {
    camera_ = std::make_unique<Camera>(config, std::move(bottom));
  }
  walk::WalkPlan w = planApproachWalk(config, nextLeg(request).walkTo);
  attempts_.push_back({{"walk", walk::walkSummary(w)}});
  if (w.trajectory) {
    firstWalk_ = w.trajectory.get();
    owned_.push_back(std::move(w.trajectory));
    walks_ = 1;
  }
}

Approach::~Approach() { stop(); }

void Approach::stop() {
  thread_.request_stop();
  if (thread_.joinable()) thread_.join();
}

void Approach::start() {
  if (walk()) thread_ = std::jthread([this](std::stop_token stop) { run(stop); });
}

void Approach::run(std::stop_token stop) {
  ApproachAsk ask;
  while (!stop.stop_requested() && !gaveUp_.load(std::memory_order_relaxed)) {
    if (asks_.take(ask)) next(ask, stop);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

void Approach::handOver(std::unique_ptr<model::JointTrajectory> t, bool isKick) {
  handoverIsKick_.store(isKick, std::memory_order_relaxed);
  handover_.store(t.get(), std::memory_order_release);
  owned_.push_back(std::move(t));
}

kick::KickRequest Approach::whereNow(const ApproachAsk& ask, const std::stop_token& stop) {
  const walk::GroundPose torsoInR =
      torsoOverSoles(config_.robot.model, config_.motion.stand.postureRad);
  const walk::GroundPose rNowInRBefore = frameMoved(ask.torsoMoved, torsoInR);
  const walk::GroundPose toNow = inverse(rNowInRBefore);
  kick::KickRequest here = request_;
  here.ballInRobotM.head<2>() = toNow.apply(request_.ballInRobotM.head<2>());
  here.targetInRobotM.head<2>() = toNow.apply(request_.targetInRobotM.head<2>());
  nlohmann::json& a = attempts_.back();
  a["torso_moved"] = poseJson(ask.torsoMoved);
  a["ball_by_odometry"] = {here.ballInRobotM.x(), here.ballInRobotM.y()};
  const std::optional<vision::PlacedPoint> seen =
      camera_ ? camera_->ballAfter(ask, stop) : std::nullopt;
  a["ball_placed_by_dms"] = seen && seen->placed;
  if (seen && seen->placed) {
    here.ballInRobotM.head<2>() = Eigen::Vector2d(seen->xM, seen->yM);
    // From here on the odometry carries the measured ball, not the first guess.
    request_.ballInRobotM.head<2>() = rNowInRBefore.apply(here.ballInRobotM.head<2>());
  }
  a["ball_now"] = {here.ballInRobotM.x(), here.ballInRobotM.y()};
  spdlog::info("approach: the {} puts the ball at ({:.3f}, {:.3f}) m now",
               seen && seen->placed ? "DMS" : "odometry", here.ballInRobotM.x(),
               here.ballInRobotM.y());
  return here;
}

void Approach::next(const ApproachAsk& ask, const std::stop_token& stop) {
  const kick::KickRequest here = whereNow(ask, stop);
  nlohmann::json& a = attempts_.back();
  const ApproachLeg leg =
      walks_ >= kMaxWalks ? ApproachLeg{ApproachLeg::Kind::Kick, {}} : nextLeg(here);
  if (leg.kind == ApproachLeg::Kind::Kick) {
    PlannedKick k = planKickRequest(here, config_.kickBody(), config_.kick);
    spdlog::info("approach: {}", k.text);
    a["kick"] = k.summary;
    if (k.trajectory) {
      handOver(std::move(k.trajectory), true);
    } else {
      spdlog::error("approach: the kick is refused after {} walks; giving up", walks_);
      gaveUp_.store(true, std::memory_order_release);
    }
    return;
  }
  walk::WalkPlan w = planApproachWalk(config_, leg.walkTo);
  attempts_.push_back({{"walk", walk::walkSummary(w)}});
  if (!w.trajectory) {
    gaveUp_.store(true, std::memory_order_release);
    return;
  }
  ++walks_;
  handOver(std::move(w.trajectory), false);
}

void Approach::afterTick(const lola::SensorFrame& sensors, motion::State state,
                         std::uint64_t playsCompleted, const walk::OdometryEstimate& odometry,
                         motion::Requests& nextTick) noexcept {
  ++ticks_;
  if (!walkStarted_ && state == motion::State::Playing) {
    walkStarted_ = true;
    odometryAtStart_ = odometry.torso;
  }
  standingTicks_ = state == motion::State::Standing ? standingTicks_ + 1 : 0;
  const bool settled = static_cast<double>(standingTicks_) * lola::kCycleS >= kSettleS;
  if (walkStarted_ && playsCompleted >= handed_ && settled && !asked_ && !kickHanded_) {
    asks_.publish({inverse(odometryAtStart_).then(odometry.torso),
                   std::chrono::steady_clock::now().time_since_epoch().count(),
                   sensors.position[lola::Joint::HeadYaw],
                   sensors.position[lola::Joint::HeadPitch]});
    asked_ = true;
  }
  if (const model::JointTrajectory* t = handover_.exchange(nullptr, std::memory_order_acquire)) {
    nextTick.play = t;
    ++handed_;
    asked_ = false;
    if (handoverIsKick_.load(std::memory_order_relaxed)) {
      kickHanded_ = true;
      kickAtTick_.store(ticks_, std::memory_order_relaxed);
    }
  }
}

bool Approach::done(std::uint64_t playsCompleted) const noexcept {
  return walk() == nullptr || gaveUp_.load(std::memory_order_acquire) ||
         (kickHanded_ && playsCompleted >= handed_);
}

nlohmann::json Approach::summary() const {
  const std::uint64_t kickTick = kickAtTick_.load(std::memory_order_relaxed);
  return {{"stance", poseJson(stanceFor(request_, 0.0))},
          {"walks", walks_},
          {"attempts", attempts_},
          {"kicked", kickTick > 0},
          {"kick_handed_over_s",
           kickTick > 0 ? nlohmann::json(static_cast<double>(kickTick) * lola::kCycleS) : nullptr}};
}

}  // namespace naokick::app

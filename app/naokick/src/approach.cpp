#include "naokick/app/approach.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <numbers>

#include "naokick/app/kick_setup.hpp"
#include "naokick/kick/kick_search.hpp"
#include "naokick/lola/cycle.hpp"
#include "naokick/model/forward_kinematics.hpp"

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

Approach::Approach(const NaokickConfig& config, const kick::KickRequest& request)
    : config_(config), request_(request) {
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
  walk::GroundPose moved;
  while (!stop.stop_requested() && !gaveUp_.load(std::memory_order_relaxed)) {
    if (moved_.take(moved)) next(moved);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

void Approach::handOver(std::unique_ptr<model::JointTrajectory> t, bool isKick) {
  handoverIsKick_.store(isKick, std::memory_order_relaxed);
  handover_.store(t.get(), std::memory_order_release);
  owned_.push_back(std::move(t));
}

void Approach::next(const walk::GroundPose& torsoMoved) {
  const walk::GroundPose torsoInR =
      torsoOverSoles(config_.robot.model, config_.motion.stand.postureRad);
  const walk::GroundPose rNowInRBefore = inverse(frameMoved(torsoMoved, torsoInR));
  kick::KickRequest here = request_;
  here.ballInRobotM.head<2>() = rNowInRBefore.apply(request_.ballInRobotM.head<2>());
  here.targetInRobotM.head<2>() = rNowInRBefore.apply(request_.targetInRobotM.head<2>());
  nlohmann::json& a = attempts_.back();
  a["torso_moved"] = poseJson(torsoMoved);
  a["ball_now"] = {here.ballInRobotM.x(), here.ballInRobotM.y()};
  spdlog::info("approach: the odometry puts the ball at ({:.3f}, {:.3f}) m now",
               here.ballInRobotM.x(), here.ballInRobotM.y());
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

void Approach::afterTick(motion::State state, std::uint64_t playsCompleted,
                         const walk::OdometryEstimate& odometry,
                         motion::Requests& nextTick) noexcept {
  ++ticks_;
  if (!walkStarted_ && state == motion::State::Playing) {
    walkStarted_ = true;
    odometryAtStart_ = odometry.torso;
  }
  standingTicks_ = state == motion::State::Standing ? standingTicks_ + 1 : 0;
  const bool settled = static_cast<double>(standingTicks_) * lola::kCycleS >= kSettleS;
  if (walkStarted_ && playsCompleted >= handed_ && settled && !asked_ && !kickHanded_) {
    moved_.publish(inverse(odometryAtStart_).then(odometry.torso));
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

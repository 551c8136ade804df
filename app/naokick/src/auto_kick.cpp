#include "naokick/app/auto_kick.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <filesystem>
#include <stdexcept>

#include "naokick/app/camera_setup.hpp"
#include "naokick/app/realtime_setup.hpp"
#include "naokick/config/number_list.hpp"
#include "naokick/kick/kick_request.hpp"
#include "naokick/vision/camera_supervisor.hpp"
#include "naokick/vision/capture_settings.hpp"
#include "naokick/vision/dms_placer.hpp"
#include "naokick/vision/perception.hpp"

namespace naokick::app {

namespace {

using Clock = std::chrono::steady_clock;

nlohmann::json pointJson(const vision::PlacedPoint& p) {
  nlohmann::json j = {{"seen", p.seen}, {"placed", p.placed}};
  if (p.seen) j["pixel"] = {p.u, p.v};
  if (p.placed) j["ground_R"] = {p.xM, p.yM};
  return j;
}

}  // namespace

struct AutoKick::Impl {
  const NaokickConfig& config;
  vision::DmsPlacer placer;
  vision::Perception perception;
  std::unique_ptr<vision::CameraSupervisor> bottom;
  std::unique_ptr<vision::CameraSupervisor> top;
  AutoKickOptions options;
  std::optional<Eigen::Vector2d> fixedTarget;
  std::optional<std::array<Eigen::Vector2d, 2>> fixedGoal;
  // Written by the vision thread, read after it is joined.
  std::uint64_t frames = 0;
  std::uint64_t ballsSeen = 0;
  std::uint64_t ballsPlaced = 0;
  std::uint64_t goalsPlaced = 0;
  std::unique_ptr<model::JointTrajectory> trajectory;
  nlohmann::json plan;
  vision::Percept plannedFrom{};
  nlohmann::json realtime = nlohmann::json::array();  // the vision thread's set-up steps

  Impl(const AutoKickOptions& o, const NaokickConfig& c)
      : config(c), placer(c.dms), perception(c.cameras, placer), options(o) {
    bottom = cameraSupervisor(o.bottomCamera, o.bottomImages, c.capture, "bottom");
    top = cameraSupervisor(o.topCamera, o.topImages, c.capture, "top");
    if (!bottom)
      throw std::invalid_argument("--auto needs --camera DEV or --images DIR (the ball)");
    if (!o.target.target.empty()) {
      const auto t = config::parseNumberList(o.target.target, 2, "--kick-target");
      fixedTarget = Eigen::Vector2d(t[0], t[1]);
    } else if (!o.target.goal.empty()) {
      const auto g = config::parseNumberList(o.target.goal, 4, "--kick-goal");
      fixedGoal =
          std::array<Eigen::Vector2d, 2>{Eigen::Vector2d(g[0], g[1]), Eigen::Vector2d(g[2], g[3])};
    } else if (!top) {
      throw std::invalid_argument(
          "--auto needs a target: --top-camera DEV, --top-images DIR, --kick-target or "
          "--kick-goal");
    }
  }
};

AutoKick::AutoKick(const AutoKickOptions& options, const NaokickConfig& config)
    : impl_(std::make_unique<Impl>(options, config)) {}

AutoKick::~AutoKick() { stop(); }

void AutoKick::stop() {
  thread_.request_stop();
  if (thread_.joinable()) thread_.join();
}

void AutoKick::start() {
  thread_ = std::jthread([this](std::stop_token stop) { run(stop); });
}

void AutoKick::afterTick(const lola::SensorFrame& sensors, motion::State stateAfterTick,
                         motion::Requests& nextTick) noexcept {
  loopState_.publish({sensors.position[lola::index(lola::Joint::HeadYaw)],
                      sensors.position[lola::index(lola::Joint::HeadPitch)]});
  vision::Percept p;
  if (percepts_.take(p)) latest_ = p;
  standingTicks_ = stateAfterTick == motion::State::Standing ? standingTicks_ + 1 : 0;
  const double standingS = static_cast<double>(standingTicks_) * lola::kCycleS;
  const bool haveTarget = impl_->fixedTarget || impl_->fixedGoal ||
                          (latest_.leftPost.placed && latest_.rightPost.placed);
  if (!asked_ && standingS >= impl_->options.settleS && latest_.ball.placed && haveTarget &&
      latest_.sequence > 0) {
    planRequests_.publish({latest_});
    asked_ = true;
  }
  if (!asked_ && standingS >= impl_->options.giveUpS) {
    outcome_.store(AutoOutcome::GaveUp, std::memory_order_release);
  }
  if (const model::JointTrajectory* t = planned_.load(std::memory_order_acquire)) {
    nextTick.play = t;
  }
}

void AutoKick::run(std::stop_token stop) {
  Impl& im = *impl_;
  nameThread("naokick-vision");
  const std::vector<RealtimeStep> steps = setUpVisionThread(im.config.realtime);
  logSteps(steps);
  im.realtime = stepsJson(steps);
  cv::Mat bottomFrame;
  cv::Mat topFrame;
  LoopState head{};
  vision::Percept percept{};
  while (!stop.stop_requested()) {
    loopState_.take(head);  // the newest head pose, if one came
    const auto now = Clock::now();
    bool fresh = false;
    if (im.bottom->poll(now, bottomFrame)) {
      percept.ball = im.perception.ball(bottomFrame, head.headYawRad, head.headPitchRad);
      im.ballsSeen += percept.ball.seen ? 1 : 0;
      im.ballsPlaced += percept.ball.placed ? 1 : 0;
      fresh = true;
    }
    if (im.top && im.top->poll(now, topFrame)) {
      im.perception.goalPosts(topFrame, head.headYawRad, head.headPitchRad, percept.leftPost,
                              percept.rightPost);
      percept.hasTopFrame = true;
      im.goalsPlaced += percept.leftPost.placed && percept.rightPost.placed ? 1 : 0;
      fresh = true;
    }
    if (fresh) {
      percept.sequence = ++im.frames;
      percept.stampNs =
          std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch())
              .count();
      percept.headYawRad = head.headYawRad;
      percept.headPitchRad = head.headPitchRad;
      percepts_.publish(percept);
    }
    PlanRequest request;
    if (planRequests_.take(request)) plan(request.percept);
    if (!fresh) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

void AutoKick::plan(const vision::Percept& p) {
  Impl& im = *impl_;
  im.plannedFrom = p;
  const Eigen::Vector2d ball(p.ball.xM, p.ball.yM);
  kick::KickRequest request;
  std::string target;
  if (im.fixedTarget) {
    request = kick::kickToward(im.config.kick, ball, *im.fixedTarget);
    target = fmt::format("target ({:.3f}, {:.3f}) from --kick-target", im.fixedTarget->x(),
                         im.fixedTarget->y());
  } else {
    std::array<Eigen::Vector2d, 2> posts;
    if (im.fixedGoal) {
      posts = *im.fixedGoal;
    } else {
      posts = {Eigen::Vector2d(p.leftPost.xM, p.leftPost.yM),
               Eigen::Vector2d(p.rightPost.xM, p.rightPost.yM)};
    }
    request = kick::kickAtGoal(im.config.kick, ball, {posts[0], posts[1]});
    target = fmt::format("goal posts ({:.3f}, {:.3f}) and ({:.3f}, {:.3f}){}", posts[0].x(),
                         posts[0].y(), posts[1].x(), posts[1].y(),
                         im.fixedGoal ? " from --kick-goal" : " placed by the DMS");
  }
  spdlog::info("auto: ball placed by the DMS at ({:.4f}, {:.4f}) m (pixel {:.1f}, {:.1f}); {}",
               ball.x(), ball.y(), p.ball.u, p.ball.v, target);
  try {
    PlannedKick k = planKickRequest(request, im.config.kickBody(), im.config.kick);
    im.plan = k.summary;
    spdlog::info("auto: {}", k.text);
    if (k.trajectory) {
      im.trajectory = std::move(k.trajectory);
      planned_.store(im.trajectory.get(), std::memory_order_release);
      outcome_.store(AutoOutcome::Planned, std::memory_order_release);
      return;
    }
    if (k.summary.contains("suggested_offset_m")) {
      const auto& o = k.summary["suggested_offset_m"];
      spdlog::warn(
          "auto: not kickable from here; walk by ({:+.3f}, {:+.3f}) m (walking comes later)",
          o[0].get<double>(), o[1].get<double>());
    }
  } catch (const std::exception& e) {
    im.plan = {{"accepted", false}, {"error", e.what()}};
    spdlog::error("auto: planning failed: {}", e.what());
  }
  outcome_.store(AutoOutcome::Refused, std::memory_order_release);
}

nlohmann::json AutoKick::summary() const {
  const Impl& im = *impl_;
  const char* outcome = "running";
  switch (outcome_.load()) {
    case AutoOutcome::Planned:
      outcome = "planned";
      break;
    case AutoOutcome::Refused:
      outcome = "refused";
      break;
    case AutoOutcome::GaveUp:
      outcome = "gave_up";
      break;
    case AutoOutcome::Running:
      break;
  }
  nlohmann::json j = {{"outcome", outcome},
                      {"frames", im.frames},
                      {"balls_seen", im.ballsSeen},
                      {"balls_placed", im.ballsPlaced},
                      {"goals_placed", im.goalsPlaced}};
  if (!im.plan.is_null()) {
    j["plan"] = im.plan;
    j["percept"] = {{"ball", pointJson(im.plannedFrom.ball)},
                    {"left_post", pointJson(im.plannedFrom.leftPost)},
                    {"right_post", pointJson(im.plannedFrom.rightPost)},
                    {"head_rad", {im.plannedFrom.headYawRad, im.plannedFrom.headPitchRad}}};
  }
  auto cam = [](const vision::CameraSupervisor* s) -> nlohmann::json {
    if (s == nullptr) return nullptr;
    const auto& c = s->counters();
    return {{"frames", c.frames},          {"opened", c.opened}, {"reopened", c.reopened},
            {"open_failed", c.openFailed}, {"errors", c.errors}, {"stalls", c.stalls},
            {"freezes", c.freezes}};
  };
  j["bottom_camera"] = cam(im.bottom.get());
  j["top_camera"] = cam(im.top.get());
  j["realtime"] = im.realtime;
  return j;
}

}  // namespace naokick::app

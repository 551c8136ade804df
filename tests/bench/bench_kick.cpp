// Compute time of the kick: one planKick of Table II (the config loaded and the contour fitted
// once, outside the loop), one evaluateKick at every tick (stride 1, the verifying pass), and one
// tick of the motion module while it plays a planned kick (what the real-time loop pays).

#include <benchmark/benchmark.h>

#include <memory>

#include "naokick/kick/whole_body_kick.hpp"
#include "naokick/motion/motion_module.hpp"

namespace {

using namespace naokick;

const model::Robot& robot() {
  static const model::Robot r = model::loadRobot(NAOKICK_CONFIG_DIR);
  return r;
}
const motion::MotionConfig& motionConfig() {
  static const motion::MotionConfig c = motion::loadMotionConfig(robot(), NAOKICK_CONFIG_DIR);
  return c;
}
const kick::KickConfig& kickConfig() {
  static const kick::KickConfig c =
      kick::loadKickConfig(std::filesystem::path(NAOKICK_CONFIG_DIR) / "kick.yaml");
  return c;
}
kick::KickBody body() {
  return {robot(), motionConfig().stand.postureRad, motionConfig().safety.speedFraction};
}
kick::KickRequest tableII() {
  const double r = kickConfig().ballRadiusM;
  return {Eigen::Vector3d(0.15, -0.05, r), Eigen::Vector3d(2.0, 0.6, r)};
}
const kick::KickPlanResult& planned() {
  static const kick::KickPlanResult p = kick::planKick(body(), kickConfig(), tableII());
  return p;
}

void BM_PlanKickTableII(benchmark::State& state) {
  const kick::KickRequest q = tableII();
  (void)kickConfig();
  for (auto _ : state) {
    const kick::KickPlanResult r = kick::planKick(body(), kickConfig(), q);
    benchmark::DoNotOptimize(r.kick.diagnostics.score);
  }
}
BENCHMARK(BM_PlanKickTableII)->Unit(benchmark::kMillisecond);

void BM_EvaluateKickStride1(benchmark::State& state) {
  const kick::KickShape shape = planned().kick.shape;
  const kick::KickRequest q = tableII();
  for (auto _ : state) {
    const kick::KickPlanResult r = kick::evaluateKick(body(), kickConfig(), q, shape, 1);
    benchmark::DoNotOptimize(r.kick.diagnostics.score);
  }
}
BENCHMARK(BM_EvaluateKickStride1)->Unit(benchmark::kMillisecond);

void BM_EvaluateKickSearchStride(benchmark::State& state) {
  const kick::KickShape shape = planned().kick.shape;
  const kick::KickRequest q = tableII();
  for (auto _ : state) {
    const kick::KickPlanResult r = kick::evaluateKick(body(), kickConfig(), q, shape, 3);
    benchmark::DoNotOptimize(r.kick.diagnostics.score);
  }
}
BENCHMARK(BM_EvaluateKickSearchStride)->Unit(benchmark::kMillisecond);

/// A perfect body: measured = commanded, one frame late.
struct Body {
  lola::SensorFrame frame;
  Body() {
    for (std::size_t i = 0; i < lola::kJointCount; ++i) {
      frame.position[i] = static_cast<float>(motionConfig().sit.postureRad[i]);
    }
    frame.accelerometer = {0.0F, 0.0F, -9.81F};
  }
  void follow(const lola::ActuatorFrame& cmd) {
    for (std::size_t i = 0; i < lola::kJointCount; ++i) {
      if (cmd.stiffness[i] > 0.0F) frame.position[i] = cmd.position[i];
      frame.stiffness[i] = cmd.stiffness[i];
    }
  }
};

/// One tick while the module plays the planned Table II kick. A trajectory is played once per
/// request, so two copies alternate: when one ends, the next tick asks for the other.
void BM_TickPlayingKick(benchmark::State& state) {
  const kick::KickPlanResult& p = planned();
  if (!p.ok()) {
    state.SkipWithError("Table II was refused");
    return;
  }
  const std::array<std::unique_ptr<model::JointTrajectory>, 2> traj{
      std::make_unique<model::JointTrajectory>(*p.kick.trajectory),
      std::make_unique<model::JointTrajectory>(*p.kick.trajectory)};
  motion::MotionModule module(robot(), motionConfig());
  Body body;
  for (int n = 0; n < 5000 && module.state() != motion::State::Standing; ++n) {
    body.follow(module.tick(body.frame, {.stand = true, .stop = false}));
  }
  if (module.state() != motion::State::Standing) {
    state.SkipWithError("the module did not stand up");
    return;
  }
  std::size_t which = 0;
  std::int64_t playing = 0;
  for (auto _ : state) {
    const auto& cmd =
        module.tick(body.frame, {.stand = true, .stop = false, .play = traj[which].get()});
    benchmark::DoNotOptimize(cmd);
    body.follow(cmd);
    if (module.state() == motion::State::Playing) {
      ++playing;
    } else {
      which = 1 - which;  // back to Standing: the other copy starts next tick
    }
  }
  state.counters["playing_fraction"] =
      static_cast<double>(playing) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_TickPlayingKick);

}  // namespace

BENCHMARK_MAIN();

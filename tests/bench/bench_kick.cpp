// Compute time of the kick: planKick over the paper's cases (Table II, the seven p_Ty targets,
// the 3 × 3 ball grid; the config loaded once, outside the loop), beside the planner without its
// warm-start table (planKickColdStart, the search before the table); one evaluateKick at every
// tick (stride 1, the verifying pass) and at the search's strides; and one tick of the motion
// module while it plays a planned kick (what the real-time loop pays).
//   build/release/bin/bench_kick --benchmark_filter=PlanKick

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <memory>
#include <string>
#include <vector>

#include "naokick/kick/kick_search.hpp"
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
  return {robot(), motionConfig().stand.postureRad, motionConfig().safety.speedFraction,
          motionConfig().servoLeadS};
}
kick::KickRequest tableII() {
  const double r = kickConfig().ballRadiusM;
  return {Eigen::Vector3d(0.15, -0.05, r), Eigen::Vector3d(2.0, 0.6, r)};
}
const kick::KickPlanResult& planned() {
  static const kick::KickPlanResult p = kick::planKick(body(), kickConfig(), tableII());
  return p;
}

/// The paper's cases (docs/kick.md, "The paper's experiments"), right leg: Table II, the seven
/// p_Ty targets from Table II's ball, the 3 × 3 ball grid toward (1.7, 0.55).
struct PaperCase {
  std::string name;
  kick::KickRequest request;
};
const std::vector<PaperCase>& paperCases() {
  static const std::vector<PaperCase> cases = [] {
    const double r = kickConfig().ballRadiusM;
    const auto at = [r](double bx, double by, double tx, double ty) {
      return kick::KickRequest{Eigen::Vector3d(bx, by, r), Eigen::Vector3d(tx, ty, r)};
    };
    std::vector<PaperCase> out{{"table2", tableII()}};
    for (const double ty : {-0.05, 0.05, 0.15, 0.25, 0.35, 0.45, 0.55}) {
      out.push_back({fmt::format("p_Ty{:+.2f}", ty), at(0.15, -0.05, 1.7, ty)});
    }
    for (const double bx : {0.12, 0.15, 0.18}) {
      for (const double by : {-0.08, -0.05, -0.02}) {
        out.push_back({fmt::format("ball({:.2f},{:+.2f})", bx, by), at(bx, by, 1.7, 0.55)});
      }
    }
    return out;
  }();
  return cases;
}

/// One case planned by `plan`, labelled with its name and result, with the evaluations per plan.
template <typename Plan>
void planCase(benchmark::State& state, Plan plan) {
  const PaperCase& c = paperCases().at(static_cast<std::size_t>(state.range(0)));
  kick::KickSearchStats stats;
  bool ok = false;
  for (auto _ : state) {
    stats = {};
    const kick::KickPlanResult r = plan(body(), kickConfig(), c.request, stats);
    ok = r.ok();
    benchmark::DoNotOptimize(r.kick.diagnostics.score);
  }
  state.SetLabel(fmt::format("{} {}{}", c.name, ok ? "executed" : "refused",
                             stats.searchedCold ? " (cold search)" : ""));
  state.counters["coarse_evals"] = stats.coarseEvaluations;
  state.counters["full_evals"] = stats.fullEvaluations;
}

void BM_PlanKick(benchmark::State& state) {
  planCase(state, [](const auto& b, const auto& c, const auto& q, auto& s) {
    return kick::planKick(b, c, q, s);
  });
}
BENCHMARK(BM_PlanKick)->DenseRange(0, 16)->Unit(benchmark::kMillisecond);

/// The planner before the warm-start table, for the comparison.
void BM_PlanKickColdStart(benchmark::State& state) {
  planCase(state, [](const auto& b, const auto& c, const auto& q, auto& s) {
    return kick::planKickColdStart(b, c, q, s);
  });
}
BENCHMARK(BM_PlanKickColdStart)->DenseRange(0, 16)->Unit(benchmark::kMillisecond);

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
    const kick::KickPlanResult r =
        kick::evaluateKick(body(), kickConfig(), q, shape, state.range(0));
    benchmark::DoNotOptimize(r.kick.diagnostics.score);
  }
}
BENCHMARK(BM_EvaluateKickSearchStride)
    ->Arg(3)   // the cold search's stride
    ->Arg(12)  // the warm start's
    ->Unit(benchmark::kMillisecond);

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

#include "walk_commands.hpp"

#include <fmt/format.h>

#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "naokick/config/config_dir.hpp"
#include "naokick/model/robot.hpp"
#include "naokick/motion/motion_config.hpp"
#include "naokick/tool/number_list.hpp"
#include "naokick/walk/walk_plan.hpp"

namespace naokick::tool {
namespace {

struct WalkOptions {
  std::string configDir = config::defaultConfigDir().string();
  std::string velocity;
  std::string to;  // x,y,θ (deg): a walk-to
  double forS = 3.0;
  bool json = false;
  std::string steps;  // CSV of the footsteps
};

void writeSteps(const walk::WalkPlan& plan, const std::string& file) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error("cannot write " + file);
  out << "step,swing,from_x,from_y,from_yaw,to_x,to_y,to_yaw\n";
  std::size_t i = 0;
  for (const walk::Footstep& s : plan.footsteps.steps) {
    out << fmt::format("{},{},{},{},{},{},{},{}\n", i++,
                       s.swing == model::Side::Left ? "left" : "right", s.from.x, s.from.y,
                       s.from.yaw, s.to.x, s.to.y, s.to.yaw);
  }
}

walk::WalkRequest requestOf(const WalkOptions& o) {
  if (o.velocity.empty() && o.to.empty()) throw UsageError("plan-walk needs --velocity or --to");
  try {
    return walk::parseWalkRequest(o.velocity, o.forS, o.to, "--velocity (vx,vy,ω in m/s, rad/s)",
                                  "--to (x,y in m, θ in degrees)");
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
}

int runPlanWalk(const WalkOptions& o) {
  const model::Robot robot = model::loadRobot(o.configDir);
  const auto motion =
      std::make_unique<motion::MotionConfig>(motion::loadMotionConfig(robot, o.configDir));
  const walk::WalkConfig config =
      walk::loadWalkConfig(std::filesystem::path(o.configDir) / "walk.yaml");
  const walk::WalkBody body{robot, motion->stand.postureRad, motion->safety.speedFraction};
  const walk::WalkPlan plan = walk::planWalk(body, config, requestOf(o));
  if (!o.steps.empty() && plan.accepted) writeSteps(plan, o.steps);
  const nlohmann::json j = walk::walkSummary(plan);
  if (o.json) {
    std::cout << j.dump(2) << "\n";
  } else if (plan.accepted) {
    std::cout << fmt::format(
        "walk: {} steps, {:.2f} s; odometry ({:.3f} m, {:.3f} m, {:.1f}°); joints at {:.0f} % "
        "of their speed ({}); ZMP ≥ {:.1f} mm inside the support sole\n",
        plan.footsteps.steps.size(), plan.diagnostics.durationS, plan.odometry().x,
        plan.odometry().y, j["odometry"][2].get<double>(), 100.0 * plan.diagnostics.maxSpeedRatio,
        lola::name(plan.diagnostics.fastestJoint), 1e3 * plan.diagnostics.minZmpMarginM);
  } else {
    std::cout << "refused: " << plan.message << "\n";
  }
  return 0;
}

}  // namespace

void addWalkCommands(CLI::App& app, std::function<int()>& run) {
  auto o = std::make_shared<WalkOptions>();
  CLI::App* cmd = app.add_subcommand(
      "plan-walk",
      "plan a walk from the stand at a velocity for a time (or to a pose), and back to the stand");
  auto* velocity =
      cmd->add_option("--velocity", o->velocity, "vx,vy,ω: m/s forward, m/s left, rad/s left");
  cmd->add_option("--to", o->to, "x,y,θ: walk to this pose in {R} (m, m, degrees)")
      ->excludes(velocity);
  cmd->add_option("--for", o->forS, "seconds at that velocity (ramps included)");
  cmd->add_option("--steps", o->steps, "write the footsteps as CSV");
  cmd->add_flag("--json", o->json, "machine-readable output");
  cmd->add_option("--config", o->configDir, "config folder");
  cmd->callback([o, &run] { run = [o] { return runPlanWalk(*o); }; });
}

}  // namespace naokick::tool

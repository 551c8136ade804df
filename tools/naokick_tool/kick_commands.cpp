#include "kick_commands.hpp"

#include <fmt/format.h>

#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>

#include "naokick/config/config_dir.hpp"
#include "naokick/kick/kick_geometry.hpp"
#include "naokick/kick/plan_summary.hpp"
#include "naokick/kick/whole_body_kick.hpp"
#include "naokick/model/robot.hpp"
#include "naokick/motion/motion_config.hpp"
#include "naokick/tool/number_list.hpp"
#include "path_plot.hpp"

namespace naokick::tool {
namespace {

struct KickOptions {
  std::string configDir = config::defaultConfigDir().string();
  bool json = false;
  std::string ball;
  std::string target;
  std::string goal;
  std::string distance;
  std::string csv;
  std::string plot;
};

nlohmann::json rows(const kick::CubicCoefficients& c) {
  nlohmann::json out = nlohmann::json::array();
  for (int i = 0; i < 4; ++i) out.push_back({c(i, 0), c(i, 1), c(i, 2)});
  return out;
}

int runPlanKick(const KickOptions& o) {
  const model::Robot robot = model::loadRobot(o.configDir);
  const auto motion =
      std::make_unique<motion::MotionConfig>(motion::loadMotionConfig(robot, o.configDir));
  const kick::KickConfig config =
      kick::loadKickConfig(std::filesystem::path(o.configDir) / "kick.yaml");
  kick::KickRequest request;
  try {
    request = kick::parseKickRequest(config, {o.ball, o.target, o.goal, o.distance}, "--");
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  const kick::KickBody body{robot, motion->stand.postureRad, motion->safety.speedFraction,
                            motion->servoLeadS};
  const kick::KickPlanResult r = kick::planKick(body, config, request);
  const kick::KickGeometryPlan& g = r.kick.geometry;
  const kick::KickDiagnostics& d = r.kick.diagnostics;
  const auto& seg = g.segments;
  nlohmann::json j = kick::planSummary(request, r);
  j["theta"] = g.thetaRad;
  j["q1"] = rows(seg.q1);
  j["q2"] = rows(seg.q2);

  if (!o.csv.empty()) {
    std::ofstream csv(o.csv);
    if (!csv) throw UsageError(fmt::format("cannot write --csv file '{}'", o.csv));
    csv << "t_s,segment,x_m,y_m,z_m\n";
    const int n = 100;
    for (int i = 0; i <= n; ++i) {
      const double t = seg.durationS() * i / n;
      const Eigen::Vector3d p = kick::positionAt(seg, t);
      csv << fmt::format("{:.5f},{},{:.6f},{:.6f},{:.6f}\n", t, t <= seg.toContactS ? "q1" : "q2",
                         p.x(), p.y(), p.z());
    }
  }

  if (!o.plot.empty()) {
    writePathPlot(
        seg, o.plot,
        fmt::format("Contact point path: ball ({:.2f}, {:.2f}) -> target ({:.2f}, {:.2f}), theta "
                    "{:.2f} deg",
                    request.ballInRobotM.x(), request.ballInRobotM.y(), request.targetInRobotM.x(),
                    request.targetInRobotM.y(), j["theta_deg"].get<double>()));
  }
  if (o.json) {
    std::cout << j.dump() << "\n";
  } else {
    std::cout << fmt::format(
        "kick {} toward ({:.3f}, {:.3f}): theta {:.2f} deg, {} leg\n"
        "  ball contact p_Bc {} ; foot contact (sole frame) {}\n"
        "  p0 {}  pk {}  pf {}  t_k {:.3f} s  t_f {:.3f} s  contact speed {:.2f} m/s\n"
        "  {}: {}\n"
        "  smallest margins: CoM {:.1f} mm, soles {:.1f} mm, ground {:.1f} mm (in the kick {:.1f} "
        "mm), joint {:.3f} rad "
        "({}), "
        "speed {:.0f} % ({})\n",
        j["ball"].dump(), request.targetInRobotM.x(), request.targetInRobotM.y(),
        j["theta_deg"].get<double>(), j["leg"].get<std::string>(), j["ball_contact"].dump(),
        j["foot_contact_in_sole"].dump(), j["p0"].dump(), j["pk"].dump(), j["pf"].dump(),
        seg.toContactS, seg.afterContactS, g.contactSpeedMps, r.ok() ? "accepted" : "refused",
        r.ok() ? "every pose checked" : r.message, d.minComMarginM * 1e3, d.minSoleGapM * 1e3,
        d.minGroundClearanceM * 1e3, d.minKickGroundClearanceM * 1e3, d.minJointSlackRad,
        lola::name(d.tightestJoint), d.maxSpeedRatio * 100.0, lola::name(d.fastestJoint));
  }
  return 0;
}

}  // namespace

void addKickCommands(CLI::App& app, std::function<int()>& run) {
  auto o = std::make_shared<KickOptions>();
  CLI::App* cmd = app.add_subcommand("plan-kick",
                                     "plan the paper's kick (KMGS) for a ball and a target in {R}");
  cmd->add_option("--ball", o->ball, "ball centre x,y in {R}, m")->required();
  auto* target = cmd->add_option("--target", o->target, "target x,y in {R}, m");
  auto* goal =
      cmd->add_option("--goal", o->goal, "goal posts x1,y1,x2,y2 in {R}, m (instead of --target)");
  target->excludes(goal);
  cmd->add_option("--kick-distance", o->distance,
                  "a pass: the ball to stop this far along K (m), by kick.yaml's ball model; "
                  "without it the fastest kick");
  cmd->add_option("--csv", o->csv, "write the contact point's path (q1, q2) as CSV");
  cmd->add_option("--plot", o->plot, "draw the contact point's path (the paper's Fig. 9) as PNG");
  cmd->add_flag("--json", o->json, "machine-readable output");
  cmd->add_option("--config", o->configDir, "config folder")->capture_default_str();
  cmd->callback([o, &run, target, goal] {
    if (target->count() == 0 && goal->count() == 0)
      throw CLI::ValidationError("plan-kick", "give --target or --goal");
    run = [o] { return runPlanKick(*o); };
  });
}

}  // namespace naokick::tool

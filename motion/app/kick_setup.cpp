#include "kick_setup.hpp"

#include <fmt/format.h>

#include <numbers>
#include <vector>

#include "naokick/config/number_list.hpp"
#include "naokick/kick/kick_geometry.hpp"
#include "naokick/kick/whole_body_kick.hpp"

namespace naokick::app {
namespace {

using config::parseNumberList;  // throws config::NumberListError, a std::invalid_argument

nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

PlannedKick planRequestedKick(const KickArguments& args, const motion::MotionConfig& motion,
                              const std::string& configDir) {
  const kick::KickConfig config =
      kick::loadKickConfig(std::filesystem::path(configDir) / "kick.yaml");
  const std::vector<double> b = parseNumberList(args.ball, 2, "--kick-ball");
  kick::KickRequest request;
  if (!args.goal.empty()) {
    const std::vector<double> g = parseNumberList(args.goal, 4, "--kick-goal");
    request = kick::kickAtGoal(config, {b[0], b[1]}, {{g[0], g[1]}, {g[2], g[3]}});
  } else {
    const std::vector<double> t = parseNumberList(args.target, 2, "--kick-target");
    request = kick::kickToward(config, {b[0], b[1]}, {t[0], t[1]});
  }

  return planKickRequest(request, motion, config);
}

PlannedKick planKickRequest(const kick::KickRequest& request, const motion::MotionConfig& motion,
                            const kick::KickConfig& config) {
  kick::KickPlanResult plan = kick::planKick(motion, config, request);
  const kick::KickGeometryPlan& g = plan.kick.geometry;
  const kick::KickDiagnostics& d = plan.kick.diagnostics;
  PlannedKick out;
  out.summary = {
      {"accepted", plan.ok()},
      {"reason", kick::refusalName(plan.reason)},
      {"message", plan.message},
      {"leg", g.kickingLeg == kick::Side::Left ? "left" : "right"},
      {"theta_deg", g.thetaRad * 180.0 / std::numbers::pi},
      {"ball", vec(request.ballInRobotM)},
      {"target", vec(request.targetInRobotM)},
      {"ball_contact", vec(g.ballContactInRobotM)},
      {"foot_contact_in_sole", vec(g.footContact.contactInSoleM)},
      {"contact_speed_mps", g.contactSpeedMps},
      {"min_com_margin_m", d.minComMarginM},
      {"min_sole_gap_m", d.minSoleGapM},
      {"max_speed_ratio", d.maxSpeedRatio},
      {"contact_error_m", d.contactErrorM},
      {"ticks", d.ticks},
      {"contact_tick", d.contactTick},
  };
  if (plan.offsetFound)
    out.summary["suggested_offset_m"] = {plan.suggestedOffsetM.x(), plan.suggestedOffsetM.y()};
  out.text = fmt::format(
      "kick: ball ({:.3f}, {:.3f}) -> target ({:.3f}, {:.3f}): theta {:.2f} deg, {} leg, p_Bc "
      "({:.4f}, {:.4f}, "
      "{:.4f}), contact speed {:.2f} m/s — {}",
      request.ballInRobotM.x(), request.ballInRobotM.y(), request.targetInRobotM.x(),
      request.targetInRobotM.y(), g.thetaRad * 180.0 / std::numbers::pi,
      g.kickingLeg == kick::Side::Left ? "left" : "right", g.ballContactInRobotM.x(),
      g.ballContactInRobotM.y(), g.ballContactInRobotM.z(), g.contactSpeedMps,
      plan.ok()
          ? fmt::format(
                "accepted: {} ticks, CoM margin {:.1f} mm, soles {:.1f} mm apart, {:.0f} % of the "
                "joint speed",
                d.ticks, d.minComMarginM * 1e3, d.minSoleGapM * 1e3, d.maxSpeedRatio * 100.0)
          : fmt::format("refused ({}): {}", kick::refusalName(plan.reason), plan.message));
  if (plan.ok()) out.trajectory = std::move(plan.kick.trajectory);
  return out;
}

}  // namespace naokick::app

#include "naokick/kick/plan_summary.hpp"

#include <fmt/format.h>

#include <numbers>
#include <vector>

#include "naokick/config/number_list.hpp"

namespace naokick::kick {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json shapeJson(const KickShape& s) {
  return {{"com_forward_m", s.comForwardM},
          {"com_inward_m", s.comInwardM},
          {"torso_lean_rad", s.torsoLeanRad},
          {"torso_pitch_rad", s.torsoPitchRad},
          {"hip_drop_m", s.hipDropM},
          {"swing_roll_rad", s.swingRollRad},
          {"swing_pitch_rad", s.swingPitchRad},
          {"kick_pitch_rad_per_m", s.kickPitchRadPerM},
          {"arm_swing_rad_per_m", s.armSwingRadPerM}};
}

nlohmann::json marginsJson(const KickDiagnostics& d) {
  return {{"min_com_margin_m", d.minComMarginM},
          {"min_sole_gap_m", d.minSoleGapM},
          {"min_ground_clearance_m", d.minGroundClearanceM},
          {"min_kick_ground_clearance_m", d.minKickGroundClearanceM},
          {"min_joint_slack_rad", d.minJointSlackRad},
          {"tightest_joint", lola::name(d.tightestJoint)},
          {"max_speed_ratio", d.maxSpeedRatio},
          {"fastest_joint", lola::name(d.fastestJoint)},
          {"contact_error_m", d.contactErrorM},
          {"contact_normal_error_deg", d.contactNormalErrorRad * kDegPerRad},
          {"min_zmp_margin_m", d.minZmpMarginM},
          {"zmp_worst_time_s", d.zmpWorstTimeS},
          {"max_support_yaw_moment_nm", d.maxYawMomentNm},
          {"swing_motor",
           {{"max_load", d.maxMotorLoad},
            {"joint", lola::name(d.motorLoadJoint)},
            {"time_s", d.motorLoadTimeS},
            {"torque_nm", d.motorLoadTorqueNm},
            {"speed_rad_per_s", d.motorLoadSpeedRadPerS}}}};
}

/// A pass's distance: one number, 0.05 … 20 m.
constexpr double kMinPassM = 0.05;
constexpr double kMaxPassM = 20.0;
double parsePassDistance(const std::string& text, std::string_view optionPrefix) {
  const double d = config::parseNumberList(
      text, 1, fmt::format("{}distance (where the ball stops along K, m)", optionPrefix))[0];
  if (!(d >= kMinPassM && d <= kMaxPassM)) {
    throw config::NumberListError(
        fmt::format("{}distance {} m is outside {} … {} m", optionPrefix, d, kMinPassM, kMaxPassM));
  }
  return d;
}

/// Each phase's length (s), from where the next one starts.
nlohmann::json phaseDurationsJson(const KickDiagnostics& d) {
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t i = 0; i < kPhaseCount; ++i) {
    const std::size_t end = i + 1 < kPhaseCount ? d.phaseStart[i + 1] : d.ticks;
    const std::size_t ticks = end > d.phaseStart[i] ? end - d.phaseStart[i] : 0;
    j[std::string(phaseName(static_cast<Phase>(i)))] = static_cast<double>(ticks) * lola::kCycleS;
  }
  return j;
}

}  // namespace

KickRequest parseKickRequest(const KickConfig& config, const KickRequestText& text,
                             std::string_view optionPrefix) {
  using config::parseNumberList;
  const std::vector<double> b =
      parseNumberList(text.ball, 2, fmt::format("{}ball (x,y in m, {{R}})", optionPrefix));
  KickRequest request;
  if (!text.goal.empty()) {
    const std::vector<double> g = parseNumberList(
        text.goal, 4, fmt::format("{}goal (x1,y1,x2,y2 of the posts in m, {{R}})", optionPrefix));
    request = kickAtGoal(config, {b[0], b[1]}, {{g[0], g[1]}, {g[2], g[3]}});
  } else {
    const std::vector<double> t =
        parseNumberList(text.target, 2, fmt::format("{}target (x,y in m, {{R}})", optionPrefix));
    request = kickToward(config, {b[0], b[1]}, {t[0], t[1]});
  }
  if (!text.distance.empty())
    request.passDistanceM = parsePassDistance(text.distance, optionPrefix);
  return request;
}

nlohmann::json planSummary(const KickRequest& request, const KickPlanResult& plan) {
  const KickGeometryPlan& g = plan.kick.geometry;
  const KickDiagnostics& d = plan.kick.diagnostics;
  nlohmann::json j = {
      {"accepted", plan.ok()},
      {"reason", refusalName(plan.reason)},
      {"message", plan.message},
      {"leg", model::sideName(g.kickingLeg)},
      {"theta_deg", g.thetaRad * kDegPerRad},
      {"ball", vec(request.ballInRobotM)},
      {"target", vec(request.targetInRobotM)},
      {"ball_contact", vec(g.ballContactInRobotM)},
      {"foot_contact", vec(g.footContactAtStandInRobotM)},
      {"foot_contact_in_sole", vec(g.footContact.contactInSoleM)},
      {"p0", vec(g.startInRobotM)},
      {"pk", vec(g.contactInRobotM)},
      {"pf", vec(g.endInRobotM)},
      {"t_k", g.segments.toContactS},
      {"t_f", g.segments.afterContactS},
      {"contact_speed_mps", g.contactSpeedMps},
      {"expected_ball_speed_mps", d.expectedBallSpeedMps},
      {"expected_distance_m", d.expectedDistanceM},
      {"pass_distance_m", request.passDistanceM > 0.0 ? nlohmann::json(request.passDistanceM)
                                                      : nlohmann::json(nullptr)},
      {"ticks", d.ticks},
      {"duration_s", static_cast<double>(d.ticks) * lola::kCycleS},
      {"phase_durations_s", phaseDurationsJson(d)},
      {"contact_tick", d.contactTick},
      {"servo_lead", {{"lead_s", d.servoLeadS}, {"speed_cut_ticks", d.leadSpeedCutTicks}}},
      {"score", d.score},
      {"shape", shapeJson(plan.kick.shape)},
  };
  j.update(marginsJson(d));
  if (plan.offsetFound) {
    j["suggested_offset_m"] = {plan.suggestedOffsetM.x(), plan.suggestedOffsetM.y()};
  }
  return j;
}

std::string planText(const KickRequest& request, const KickPlanResult& plan) {
  const KickGeometryPlan& g = plan.kick.geometry;
  const KickDiagnostics& d = plan.kick.diagnostics;
  const std::string verdict =
      plan.ok() ? fmt::format(
                      "accepted: {} ticks, CoM margin {:.1f} mm, soles {:.1f} mm apart, {:.0f} % "
                      "of the joint speed",
                      d.ticks, d.minComMarginM * 1e3, d.minSoleGapM * 1e3, d.maxSpeedRatio * 100.0)
                : fmt::format("refused ({}): {}", refusalName(plan.reason), plan.message);
  return fmt::format(
      "kick: ball ({:.3f}, {:.3f}) -> target ({:.3f}, {:.3f}): theta {:.2f} deg, {} leg, p_Bc "
      "({:.4f}, {:.4f}, {:.4f}), contact speed {:.2f} m/s — {}",
      request.ballInRobotM.x(), request.ballInRobotM.y(), request.targetInRobotM.x(),
      request.targetInRobotM.y(), g.thetaRad * kDegPerRad, model::sideName(g.kickingLeg),
      g.ballContactInRobotM.x(), g.ballContactInRobotM.y(), g.ballContactInRobotM.z(),
      g.contactSpeedMps, verdict);
}

}  // namespace naokick::kick

#include "naokick/kick/plan_geometry.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

namespace naokick::kick {

std::string_view reasonName(PlanReason r) {
  switch (r) {
    case PlanReason::Ok:
      return "ok";
    case PlanReason::InvalidInput:
      return "invalid-input";
    case PlanReason::TargetAtBall:
      return "target-at-ball";
    case PlanReason::ContactUnreachable:
      return "contact-unreachable";
    case PlanReason::BadSegments:
      return "bad-segments";
  }
  return "?";
}

KickRequest kickToward(const KickConfig& config, const Eigen::Vector2d& ballXYM,
                       const Eigen::Vector2d& targetXYM) {
  KickRequest r;
  r.ballInRobotM = Eigen::Vector3d(ballXYM.x(), ballXYM.y(), config.ballRadiusM);
  r.targetInRobotM = Eigen::Vector3d(targetXYM.x(), targetXYM.y(), config.ballRadiusM);
  return r;
}

KickRequest kickAtGoal(const KickConfig& config, const Eigen::Vector2d& ballXYM,
                       const GoalPostsInRobot& goal) {
  KickRequest r = kickToward(config, ballXYM, ballXYM);
  r.targetInRobotM = goalTarget(goal, kickingLeg(r.ballInRobotM), config.goalTargetInsetFraction);
  return r;
}

KickFreeParameters defaultFreeParameters(const KickConfig& config, double standFeetApartM) {
  KickFreeParameters f;
  f.startOffsetAlongKUpM = config.startOffsetAlongKUpM;
  f.endOffsetAlongKUpM = config.endOffsetAlongKUpM;
  f.toContactS = config.toContactS;
  f.afterContactS = config.afterContactS;
  f.swingSoleRotationInRobot = Eigen::Matrix3d::Identity();
  f.standFeetApartM = standFeetApartM;
  return f;
}

KickGeometryResult planKickGeometry(const FootContour& footFront, const KickConfig& config,
                                    const Eigen::Vector3d& ballInRobot,
                                    const Eigen::Vector3d& targetInRobot,
                                    const KickFreeParameters& free) {
  KickGeometryResult out;
  const auto fail = [&out](PlanReason r, std::string text) {
    out.plan = KickGeometryPlan{};
    out.reason = r;
    out.message = std::move(text);
    return out;
  };
  if (!ballInRobot.allFinite() || !targetInRobot.allFinite() ||
      !free.startOffsetAlongKUpM.allFinite() || !free.endOffsetAlongKUpM.allFinite() ||
      !std::isfinite(free.standFeetApartM)) {
    return fail(PlanReason::InvalidInput, "the ball, the target or a free parameter is not finite");
  }
  // Below a millimetre the direction to the target is noise.
  if ((targetInRobot - ballInRobot).head<2>().norm() < 1e-3) {
    return fail(PlanReason::TargetAtBall, "the target is less than 1 mm from the ball");
  }

  KickGeometryPlan& p = out.plan;
  p.kickingLeg = kickingLeg(ballInRobot);
  p.thetaRad = kickAngleRad(ballInRobot, targetInRobot);
  p.kickDirectionInRobot = kickDirection(p.thetaRad);
  p.ballContactInRobotM = ballContactPoint(ballInRobot, p.thetaRad, config.ballRadiusM);

  p.swingSoleRotationInRobot = free.swingSoleRotationInRobot;
  p.footContact = solveFootContact(footFront, p.kickingLeg, p.swingSoleRotationInRobot,
                                   p.kickDirectionInRobot, config.contactHeightAboveSoleM);
  if (!p.footContact.ok()) {
    return fail(
        PlanReason::ContactUnreachable,
        fmt::format("{} foot, θ = {:.2f}°: {}", p.kickingLeg == Side::Right ? "right" : "left",
                    p.thetaRad * 180.0 / std::numbers::pi, p.footContact.message));
  }
  const Eigen::Vector3d standSoleOrigin(
      0.0, model::sideSign(p.kickingLeg) * free.standFeetApartM / 2.0, 0.0);
  p.footContactAtStandInRobotM = standSoleOrigin + p.footContact.contactInSoleM;

  const Eigen::Vector3d& k = p.kickDirectionInRobot;
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  p.contactInRobotM = p.ballContactInRobotM;
  p.startInRobotM = p.ballContactInRobotM + free.startOffsetAlongKUpM.x() * k +
                    free.startOffsetAlongKUpM.y() * up;
  p.endInRobotM =
      p.ballContactInRobotM + free.endOffsetAlongKUpM.x() * k + free.endOffsetAlongKUpM.y() * up;

  CubicSegmentsResult segments = solveCubicSegments(
      p.startInRobotM, p.contactInRobotM, p.endInRobotM, free.toContactS, free.afterContactS);
  if (!segments.ok()) return fail(PlanReason::BadSegments, segments.message);
  p.segments = segments.segments;
  p.contactSpeedMps = contactSpeed(p.segments);
  out.reason = PlanReason::Ok;
  return out;
}

KickGeometryResult planKickGeometry(const FootContour& footFront, const KickConfig& config,
                                    const KickRequest& request, const KickFreeParameters& free) {
  return planKickGeometry(footFront, config, request.ballInRobotM, request.targetInRobotM, free);
}

KickGeometryResult planKickAtGoal(const FootContour& footFront, const KickConfig& config,
                                  const Eigen::Vector3d& ballInRobot, const GoalPostsInRobot& goal,
                                  const KickFreeParameters& free) {
  const Eigen::Vector3d target =
      goalTarget(goal, kickingLeg(ballInRobot), config.goalTargetInsetFraction);
  return planKickGeometry(footFront, config, ballInRobot, target, free);
}

Eigen::Vector3d swingSoleOriginAt(const KickGeometryPlan& plan, double tS) {
  return positionAt(plan.segments, tS) -
         plan.swingSoleRotationInRobot * plan.footContact.contactInSoleM;
}

}  // namespace naokick::kick

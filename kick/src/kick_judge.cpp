#include "kick_judge.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "naokick/lola/joints.hpp"

namespace naokick::kick::judge {
namespace {

/// A swing-leg joint may need at most all of what its motor gives at its speed (the torque–speed
/// line, swing_torque.hpp): past it the servo cannot follow, whatever its gains. A requirement,
/// not a searched margin: the kicks it would refuse are the passes faster than the fastest kick
/// (the Table II kick needs 43 %).
constexpr double kMaxMotorLoad = 1.0;
/// Requirements the issue sets on an executed kick.
constexpr double kContactToleranceM = 0.002;
constexpr double kNormalToleranceRad = 0.5 * std::numbers::pi / 180.0;
/// The swing sole may not go below the ground at any judged tick (the touch-down tick itself is
/// not judged). An earlier 0.1 mm allowance is gone: the search rode it in mid-kick.
constexpr double kGroundToleranceM = 0.0;
// The score's scales, to put every margin in metres: 5 cm per radian of joint slack
// (kJointScoreMPerRad), 2 cm per 100 % of the allowed joint speed. The kicking sole's yaw drift
// from the kick phase's start to contact (the shared HipYawPitch turns it as the hip pitches) is
// scored as a margin below 4°, at the joints' 5 cm per rad. The body's sole lags a fast-turning
// command, and in the physics body a drift of 2–3° rolled the ball 2–3.5° off θ (docs/physics.md).
constexpr double kYawScoreMPerRad = 0.05;
constexpr double kYawDriftLimitRad = 4.0 * std::numbers::pi / 180.0;
constexpr double kSpeedScoreM = 0.02;
// The contact counts 0.25 mm per mm of miss and 0.05 m per rad of normal error (0.9 mm per
// degree): steep enough that the search trades the swing sole's roll against its pitch to keep
// the contour's normal horizontal (a roll alone tilts it out of the plane).
constexpr double kContactScorePerM = 0.25;
constexpr double kNormalScoreMPerRad = kJointScoreMPerRad;
/// A requirement that only has to be met (ground, contact) stands in the score as this while it
/// holds: never the smallest margin, and too far above it to pull the soft minimum.
constexpr double kRequirementMetM = 1.0;

/// The search's soft minimum: −τ·log Σ exp(−mᵢ/τ), which lies within τ·log n below the
/// smallest margin and rises with every margin. τ = 1 mm: margins 5 mm above the smallest pull
/// at under 1 % of its weight.
constexpr double kSoftMinTauM = 0.001;
double softMinM(std::initializer_list<double> margins) {
  const double lowest = std::min(margins);
  double sum = 0.0;
  for (const double m : margins) sum += std::exp(-(m - lowest) / kSoftMinTauM);
  return lowest - kSoftMinTauM * std::log(sum);
}

}  // namespace

Margins marginsOf(const KickDiagnostics& d, const KickConfig& c, double reachScoreM,
                  double yawArmM) {
  Margins m;
  m.comM = d.minComMarginM - c.comMarginM;
  m.soleGapM = d.minSoleGapM - c.footClearanceM;
  m.groundM = std::min(d.minGroundClearanceM + kGroundToleranceM,
                       d.minKickGroundClearanceM - c.groundClearanceM);
  m.speedM = kSpeedScoreM * (1.0 - d.maxSpeedRatio);
  m.contactM = std::min(kContactScorePerM * (kContactToleranceM - d.contactErrorM),
                        kNormalScoreMPerRad * (kNormalToleranceRad - d.contactNormalErrorRad));
  m.reachM = reachScoreM;
  m.yawDriftM = kYawScoreMPerRad * (kYawDriftLimitRad - d.swingYawDriftRad);
  m.zmpM = d.minZmpMarginM - c.zmpMarginM;
  m.yawM = yawArmM - d.maxYawArmM;
  return m;
}

/// The score is the smallest margin of what is worth maximising (CoM margin, sole gap, speed
/// headroom, joint slack or, for an unreachable pose, minus its miss, yaw drift); the
/// requirements that only have to be met (ground, contact) count only when they fail. The
/// search climbs the soft minimum of the same margins.
void score(const Margins& m, KickDiagnostics& d) {
  const std::initializer_list<double> margins = {m.comM,
                                                 m.soleGapM,
                                                 m.speedM,
                                                 m.reachM,
                                                 m.yawDriftM,
                                                 m.zmpM,
                                                 m.yawM,
                                                 m.groundM < 0.0 ? m.groundM : kRequirementMetM,
                                                 m.contactM < 0.0 ? m.contactM : kRequirementMetM};
  d.score = std::min(margins);
  d.searchScore = softMinM(margins);
}

/// The first requirement the kick fails, in the order a refusal names them; None if it passes.
KickRefusal refusalFor(const Margins& m, const KickDiagnostics& d, bool unreachable) {
  if (unreachable) return KickRefusal::Unreachable;
  if (m.comM < 0.0) return KickRefusal::ComMargin;
  if (m.zmpM < 0.0) return KickRefusal::ZmpMargin;
  if (m.yawM < 0.0) return KickRefusal::SupportYaw;
  if (m.soleGapM < 0.0) return KickRefusal::FootCollision;
  if (m.groundM < 0.0) return KickRefusal::GroundContact;
  if (d.maxSpeedRatio > 1.0) return KickRefusal::JointSpeed;
  if (d.maxMotorLoad > kMaxMotorLoad) return KickRefusal::MotorTorque;
  if (m.contactM < 0.0) return KickRefusal::ContactMiss;
  return KickRefusal::None;
}

/// What a refusal of a built kick says: the figure that failed and what it needs.
std::string refusalMessage(KickRefusal r, const KickDiagnostics& d, const KickConfig& c,
                           const std::string& worstUnreachable, double yawArmM) {
  switch (r) {
    case KickRefusal::Unreachable:
      return worstUnreachable;
    case KickRefusal::ComMargin:
      return fmt::format("the CoM comes {:.1f} mm from the support sole's edge (needs {:.1f} mm)",
                         d.minComMarginM * 1e3, c.comMarginM * 1e3);
    case KickRefusal::ZmpMargin:
      return fmt::format(
          "the ZMP comes {:.1f} mm from the support sole's edge at t = {:.3f} s (needs {:.1f} mm)",
          d.minZmpMarginM * 1e3, d.zmpWorstTimeS, c.zmpMarginM * 1e3);
    case KickRefusal::SupportYaw:
      return fmt::format(
          "the swing turns the support foot with {:.2f} N·m, {:.1f} mm of friction arm (holds "
          "{:.1f} mm at μ = {:.2f})",
          d.maxYawMomentNm, d.maxYawArmM * 1e3, yawArmM * 1e3, c.supportYawFriction);
    case KickRefusal::FootCollision:
      return fmt::format("the soles come {:.1f} mm apart (needs {:.1f} mm)", d.minSoleGapM * 1e3,
                         c.footClearanceM * 1e3);
    case KickRefusal::GroundContact:
      return d.minGroundClearanceM < 0.0
                 ? fmt::format("the swing sole dips {:.1f} mm into the ground",
                               -d.minGroundClearanceM * 1e3)
                 : fmt::format(
                       "in the kick the swing sole comes {:.1f} mm above the ground (needs "
                       "{:.1f} mm)",
                       d.minKickGroundClearanceM * 1e3, c.groundClearanceM * 1e3);
    case KickRefusal::JointSpeed:
      return fmt::format("{} would move at {:.0f} % of its allowed speed",
                         lola::name(d.fastestJoint), d.maxSpeedRatio * 100.0);
    case KickRefusal::MotorTorque:
      return fmt::format(
          "{} would need {:.2f} N·m at {:.2f} rad/s (t = {:.3f} s), {:.0f} % of what its motor "
          "gives at that speed",
          lola::name(d.motorLoadJoint), std::abs(d.motorLoadTorqueNm),
          std::abs(d.motorLoadSpeedRadPerS), d.motorLoadTimeS, d.maxMotorLoad * 100.0);
    case KickRefusal::ContactMiss:
      return fmt::format(
          "the foot meets the ball {:.2f} mm from p_Bc with its normal {:.2f}° off K",
          d.contactErrorM * 1e3, d.contactNormalErrorRad * 180.0 / std::numbers::pi);
    case KickRefusal::None:
    case KickRefusal::Geometry:
    case KickRefusal::TooLong:
    case KickRefusal::BallInFoot:
    case KickRefusal::PassTooLong:
      break;  // none of a built kick's margins: nothing to say here
  }
  return {};
}

}  // namespace naokick::kick::judge

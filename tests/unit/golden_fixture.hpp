#pragma once
// Plans one kick with the project's real config and reduces it to what the golden files pin:
// the trajectory and a header line of the plan's figures. The one place the golden test touches
// the planner's API.

#include <fmt/format.h>

#include <Eigen/Core>
#include <array>
#include <numbers>
#include <string>
#include <vector>

#include "kick_fixture.hpp"
#include "motion_fixture.hpp"
#include "naokick/kick/whole_body_kick.hpp"

namespace naokick::test {

struct GoldenRow {
  int support = 0;  // 0 both, 1 left, 2 right
  std::array<double, lola::kJointCount> q{};
};

struct GoldenKick {
  std::string header;  // θ, leg, ticks, contact tick, phase starts, the chosen shape
  std::vector<GoldenRow> rows;
};

inline GoldenKick plannedGolden(const Eigen::Vector2d& ballXYM, const Eigen::Vector2d& targetXYM) {
  const kick::KickRequest request = kick::kickToward(kickConfig(), ballXYM, targetXYM);
  const kick::KickPlanResult plan = kick::planKick(realKickBody(), kickConfig(), request);
  GoldenKick out;
  const kick::KickDiagnostics& d = plan.kick.diagnostics;
  const kick::KickShape& s = plan.kick.shape;
  out.header = fmt::format(
      "ok {} theta_deg {:.12f} ticks {} contact_tick {} phases {},{},{},{},{} shape {:.9f} "
      "{:.9f} {:.9f} {:.9f} {:.9f} {:.9f} {:.9f} {:.9f} {:.9f} {:.9f} {:.9f}",
      plan.ok(), plan.kick.geometry.thetaRad * 180.0 / std::numbers::pi, d.ticks, d.contactTick,
      d.phaseStart[0], d.phaseStart[1], d.phaseStart[2], d.phaseStart[3], d.phaseStart[4],
      s.comForwardM, s.comInwardM, s.torsoLeanRad, s.torsoPitchRad, s.hipDropM, s.swingRollRad,
      s.swingPitchRad, s.startOffsetAlongKUpM.x(), s.startOffsetAlongKUpM.y(),
      s.endOffsetAlongKUpM.x(), s.endOffsetAlongKUpM.y());
  if (!plan.kick.trajectory) return out;
  // The plan's own poses: the golden file pins the planner, not the servo lead's commands.
  const auto& t = *plan.kick.trajectory;
  for (std::size_t i = 0; i < t.size(); ++i) {
    GoldenRow row;
    row.support = static_cast<int>(t.support(i));
    for (std::size_t j = 0; j < lola::kJointCount; ++j) row.q[j] = plan.kick.plannedPoses[i][j];
    out.rows.push_back(row);
  }
  return out;
}

}  // namespace naokick::test

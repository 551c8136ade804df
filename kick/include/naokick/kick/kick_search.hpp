#pragma once
// The shape search behind planKick, opened up for what needs more than its answer: how many
// kicks it evaluated, the search without the warm-start table (today's comparison and the
// table's own source), and the free parameters in the search's order (what the table stores).

#include <vector>

#include "naokick/kick/whole_body_kick.hpp"

namespace naokick::kick {

/// What one plan cost and which way it went.
struct KickSearchStats {
  int coarseEvaluations = 0;  // evaluateKick at a stride > 1 (searching)
  int fullEvaluations = 0;    // … at every tick (verifying, polishing)
  bool warmStarted = false;   // the table's start, refined and verified, was the answer
  bool searchedCold = false;  // the search from the two fixed starts ran (no start, or it failed)
};

/// planKick, counting what it did. Not real-time safe.
[[nodiscard]] KickPlanResult planKick(const KickBody& body, const KickConfig& config,
                                      const KickRequest& request, KickSearchStats& stats);

/// The planner without the warm-start table: the pattern search from the two fixed starts
/// (≤ 2 × 160 evaluations at stride 3, polish, step suggestion). What planKick falls back on and
/// what the table is computed with. Not real-time safe (≈ 0.3 s, release).
[[nodiscard]] KickPlanResult planKickColdStart(const KickBody& body, const KickConfig& config,
                                               const KickRequest& request, KickSearchStats& stats);

/// The cold search's verified kick for the request's right-leg twin, with no step suggestion:
/// a warm-start table entry.
[[nodiscard]] KickPlanResult searchTwinFromColdStarts(const KickBody& body,
                                                      const KickConfig& config,
                                                      const KickRequest& request);

/// Where the paper's Table II kick has its ball in {R}: (0.15, −0.05) for the right leg, its
/// mirror for the left. The spot refused kicks' steps aim for, and an approach's stance.
[[nodiscard]] Eigen::Vector2d tableIIBallSpot(model::Side kickingLeg);

/// The shape's free parameters in the search's order, and their count.
[[nodiscard]] std::vector<double> searchedValues(const KickShape& shape);
[[nodiscard]] std::size_t searchedValueCount();

}  // namespace naokick::kick

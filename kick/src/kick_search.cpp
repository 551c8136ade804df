// The online choice of what the paper leaves free (kick-feasibility.md): a bounded pattern search
// (coordinate steps that shrink when no step helps) maximising a soft minimum of the kick's
// normalised margins, then a check of the best shapes at every tick against the hard minimum.
// It starts from the warm-start table's shape for the request and takes a few small steps at a
// coarse stride; when that shape does not verify (or the table has none), it searches from the
// two fixed starts as before the table. A refused kick is searched for a step of the robot that
// would let it fit.

#include "naokick/kick/kick_search.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include "naokick/kick/kick_geometry.hpp"
#include "naokick/kick/warm_start_table.hpp"
#include "naokick/kick/whole_body_kick.hpp"

namespace naokick::kick {
namespace {

/// One free parameter: where it lives in the shape, its bounds and the search's first step.
struct Axis {
  double& (*field)(KickShape&);
  double lo;
  double hi;
  double step;
};

// Bounds from kick-feasibility.md and the model: the CoM anywhere inside the support sole with
// ≥ 10 mm to spare (the outline is 0.162 × 0.086 m, its centre 5 mm outward of the ankle: inward
// 0.033 m leaves 10 mm to the inner edge); torso lean and pitch, hip height (a negative drop
// raises the hips), the swing sole's roll and pitch in the air inside the ankle's range, and the
// via points p_Rc,0 and p_Rc,f in the vertical plane of K.
constexpr std::array<Axis, 13> kAxes{{
    {[](KickShape& s) -> double& { return s.comInwardM; }, -0.010, 0.033, 0.012},
    {[](KickShape& s) -> double& { return s.torsoLeanRad; }, -0.10, 0.35, 0.08},
    {[](KickShape& s) -> double& { return s.swingRollRad; }, -0.30, 0.40, 0.10},
    {[](KickShape& s) -> double& { return s.comForwardM; }, -0.040, 0.050, 0.015},
    {[](KickShape& s) -> double& { return s.hipDropM; }, -0.030, 0.040, 0.010},
    {[](KickShape& s) -> double& { return s.swingPitchRad; }, -0.25, 0.25, 0.08},
    {[](KickShape& s) -> double& { return s.startOffsetAlongKUpM.x(); }, -0.070, -0.030, 0.010},
    {[](KickShape& s) -> double& { return s.startOffsetAlongKUpM.y(); }, 0.000, 0.050, 0.010},
    {[](KickShape& s) -> double& { return s.endOffsetAlongKUpM.x(); }, 0.020, 0.050, 0.010},
    {[](KickShape& s) -> double& { return s.endOffsetAlongKUpM.y(); }, 0.000, 0.030, 0.008},
    {[](KickShape& s) -> double& { return s.torsoPitchRad; }, -0.10, 0.25, 0.06},
    {[](KickShape& s) -> double& { return s.kickPitchRadPerM; }, 0.0, 8.0, 2.0},
    {[](KickShape& s) -> double& { return s.armSwingRadPerM; }, 0.0, 8.0, 2.0},
}};

constexpr std::size_t kSearchStride = 3;   // every third tick computed while ranking shapes
constexpr int kEvaluationsPerStart = 160;  // ~1 ms each at stride 3 (RelWithDebInfo)
/// When the best shape fails at every tick (the search's stride hides a peak), it is polished
/// at stride 1 with small steps (~3 ms an evaluation).
constexpr int kPolishEvaluations = 40;
constexpr double kPolishStepScale = 0.25;
/// Evaluations for re-searching the shape at a suggested step far from here.
constexpr int kEvaluationsAtStep = 80;
constexpr double kMinStepFraction = 1.0 / 16.0;  // stop when every step has halved 4 times
/// An improvement must beat this (m) to count: keeps mirrored requests on mirrored paths when
/// their scores differ only by rounding.
constexpr double kImprovementM = 1e-6;

/// A table start that does not verify (a blend of shapes whose contact normal sits near its
/// 0.5° limit may pass it) takes a few small steps (1/12 of the cold search's first step on each
/// axis: one step more or less for a ball 0.3 mm away stays within the shape's stability bounds)
/// at a coarse stride, the kick phase still at every tick, before the cold search is tried.
constexpr std::size_t kWarmStride = 12;
constexpr int kWarmEvaluations = 8;
constexpr double kWarmStepScale = 1.0 / 12.0;

KickRequest shifted(const KickRequest& r, const Eigen::Vector2d& stepM) {
  KickRequest out = r;
  out.ballInRobotM.head<2>() -= stepM;
  out.targetInRobotM.head<2>() -= stepM;
  return out;
}

/// The search may not buy margin by kicking softer: the contact speed |q1′(t_k)| stays at least
/// what the config's via points give (less this), 5 cm of score per m/s short of it.
constexpr double kContactSpeedSlackMps = 0.005;
constexpr double kContactSpeedScoreMPerMps = 0.05;

struct Searcher {
  const KickBody& body;
  const KickConfig& config;
  const KickRequest& request;
  KickSearchStats& stats;
  double nominalContactSpeedMps = 0.0;
  std::size_t stride = kSearchStride;
  int evaluations = 0;  // this searcher's own, for its budget

  /// evaluateKick, counted in the plan's stats.
  KickPlanResult evaluate(const KickRequest& q, const KickShape& s, std::size_t everyNth) const {
    ++(everyNth == 1 ? stats.fullEvaluations : stats.coarseEvaluations);
    return evaluateKick(body, config, q, s, everyNth);
  }

  /// The kick's search score (the soft minimum of its margins), and short of the nominal
  /// contact speed, how far short.
  double score(const KickShape& s) {
    ++evaluations;
    const KickPlanResult r = evaluate(request, s, stride);
    return std::min(r.kick.diagnostics.searchScore, speedTerm(r));
  }
  double speedTerm(const KickPlanResult& r) const {
    if (r.reason == KickRefusal::Geometry) return r.kick.diagnostics.searchScore;
    const double shortMps =
        nominalContactSpeedMps - kContactSpeedSlackMps - r.kick.geometry.contactSpeedMps;
    return shortMps > 0.0 ? -kContactSpeedScoreMPerMps * shortMps : 1.0;
  }

  /// Pattern search from `start`: try ± the step on each axis, keep the first that improves
  /// (and keep going that way while it does), halve an axis's step when neither helps.
  std::pair<KickShape, double> climb(KickShape x, int budget, double firstStepScale = 1.0) {
    for (const Axis& a : kAxes) a.field(x) = std::clamp(a.field(x), a.lo, a.hi);
    double fx = score(x);
    std::array<double, kAxes.size()> step{};
    for (std::size_t i = 0; i < kAxes.size(); ++i) step[i] = kAxes[i].step * firstStepScale;
    const int stop = evaluations + budget;
    while (evaluations < stop) {
      bool any = false;
      for (std::size_t i = 0; i < kAxes.size() && evaluations < stop; ++i) {
        const Axis& a = kAxes[i];
        if (step[i] < a.step * kMinStepFraction) continue;
        any = true;
        bool moved = false;
        for (const double dir : {+1.0, -1.0}) {
          for (;;) {
            KickShape trial = x;
            double& v = a.field(trial);
            const double next = std::clamp(v + dir * step[i], a.lo, a.hi);
            if (std::abs(next - v) < 1e-12 || evaluations >= stop) break;
            v = next;
            const double f = score(trial);
            if (f <= fx + kImprovementM) break;
            x = trial;
            fx = f;
            moved = true;
          }
          if (moved) break;
        }
        if (!moved) step[i] *= 0.5;
      }
      if (!any) break;
    }
    return {x, fx};
  }
};

/// The starting shapes: the config's (CoM over the sole centre, upright, flat foot) and one
/// leaning over the support leg with the CoM inward and the swing foot rolled (what angled
/// kicks need, kick-feasibility.md).
std::array<KickShape, 2> starts(const KickConfig& config) {
  std::array<KickShape, 2> out{defaultShape(config), defaultShape(config)};
  out[1].comInwardM = 0.02;
  out[1].torsoLeanRad = 0.12;
  out[1].swingRollRad = 0.15;
  out[1].hipDropM = 0.01;
  out[1].startOffsetAlongKUpM.y() = 0.03;
  return out;
}

/// A shape the search found and its search score.
using FoundShape = std::pair<KickShape, double>;

/// The request for the right leg: y → −y when the left leg kicks. The shape is side-relative,
/// so both legs get the same search and a mirrored request the same shape.
KickRequest rightLegTwin(const KickRequest& request) {
  KickRequest twin = request;
  if (request.ballInRobotM.y() > 0.0) {
    twin.ballInRobotM.y() = -twin.ballInRobotM.y();
    twin.targetInRobotM.y() = -twin.targetInRobotM.y();
  }
  return twin;
}

/// A climb from each start, best first.
std::vector<FoundShape> searchShapes(Searcher& search) {
  std::vector<FoundShape> found;
  for (const KickShape& start : starts(search.config)) {
    found.push_back(search.climb(start, kEvaluationsPerStart));
  }
  std::stable_sort(found.begin(), found.end(), [](const auto& a, const auto& b) {
    return a.second > b.second + kImprovementM;
  });
  return found;
}

/// `other` replaces `best` when it passes or scores higher.
void keepBetter(KickPlanResult& best, KickPlanResult other) {
  if (other.ok() || other.kick.diagnostics.score > best.kick.diagnostics.score) {
    best = std::move(other);
  }
}

/// The found shapes verified at every tick on the request itself, best first; the first that
/// passes is the kick. (The search score lies below the smallest margin, so a shape it rates
/// just below 0 may still pass.) If none does, the best is polished at every tick: the search's
/// stride can hide a short peak.
KickPlanResult verifyShapes(const Searcher& search, const KickRequest& request,
                            const std::vector<FoundShape>& found) {
  KickPlanResult result = search.evaluate(request, found.front().first, 1);
  for (std::size_t i = 1; i < found.size() && !result.ok(); ++i) {
    keepBetter(result, search.evaluate(request, found[i].first, 1));
  }
  if (!result.ok() && result.reason != KickRefusal::Geometry) {
    Searcher polish{
        search.body, search.config, request, search.stats, search.nominalContactSpeedMps, 1};
    const KickShape polished =
        polish.climb(result.kick.shape, kPolishEvaluations, kPolishStepScale).first;
    keepBetter(result, search.evaluate(request, polished, 1));
  }
  return result;
}

/// The config's shape with the search's values set.
KickShape shapeOf(const KickConfig& config, const std::vector<double>& values) {
  KickShape shape = defaultShape(config);
  for (std::size_t i = 0; i < kAxes.size(); ++i) kAxes[i].field(shape) = values[i];
  return shape;
}

/// The table's start for the right-leg twin of a request, if it has one.
std::optional<KickShape> warmStart(const KickConfig& config, const KickRequest& twin) {
  const double theta = kickAngleRad(twin.ballInRobotM, twin.targetInRobotM);
  const std::optional<std::vector<double>> values =
      warmStartValues(twin.ballInRobotM.x(), twin.ballInRobotM.y(), theta, kAxes.size());
  if (!values) return std::nullopt;
  return shapeOf(config, *values);
}

// The step search: a grid of steps around here, then around the step that puts the ball where
// the paper's Table II kick has it.
constexpr double kStepGridM = 0.02;  // steps of 2 cm …
constexpr int kStepGridReach = 3;    // … up to 6 cm along each axis
/// The Table II ball in {R} for the right leg, (0.15, −0.05); the left leg's is its mirror.
constexpr double kTableIIBallXM = 0.15;
constexpr double kTableIIBallRightYM = -0.05;
/// A ball farther than this from the Table II spot is also tried from around that spot.
constexpr double kFarFromTableIISpotM = 0.07;
bool farFromTableIISpot(const Eigen::Vector2d& toSpot) {
  return toSpot.norm() > kFarFromTableIISpotM;
}
/// Steps whose lengths differ by less than this keep their grid order.
constexpr double kStepLengthTieM = 1e-12;

/// +1 when the right leg kicks (the ball at y < 0), −1 when the left one does.
double rightLegSign(const KickRequest& request) {
  return request.ballInRobotM.y() < 0.0 ? 1.0 : -1.0;
}

/// The step that puts the ball on the Table II spot for its kicking leg.
Eigen::Vector2d stepToTableIISpot(const KickRequest& request) {
  return request.ballInRobotM.head<2>() -
         tableIIBallSpot(rightLegSign(request) > 0.0 ? model::Side::Right : model::Side::Left);
}

/// The step grid's cells (±6 cm, 2 cm apart), nearest first.
std::vector<Eigen::Vector2d> stepGrid() {
  std::vector<Eigen::Vector2d> grid;
  for (int ix = -kStepGridReach; ix <= kStepGridReach; ++ix) {
    for (int iy = -kStepGridReach; iy <= kStepGridReach; ++iy) {
      grid.emplace_back(kStepGridM * ix, kStepGridM * iy);
    }
  }
  std::stable_sort(grid.begin(), grid.end(), [](const auto& a, const auto& b) {
    return a.norm() < b.norm() - kStepLengthTieM;
  });
  return grid;
}

/// The steps around the one that puts the ball on the Table II spot, nearest to it first, in the
/// kicking side's frame so that mirrored requests find mirrored steps.
std::vector<Eigen::Vector2d> stepsAroundTableIISpot(const KickRequest& request,
                                                    const Eigen::Vector2d& toTableIISpot) {
  const double side = rightLegSign(request);
  std::vector<Eigen::Vector2d> steps;
  for (const Eigen::Vector2d& cell : stepGrid()) {
    steps.emplace_back(toTableIISpot.x() + cell.x(), toTableIISpot.y() + side * cell.y());
  }
  return steps;
}

/// The steps to try, nearest first: around here, then (for a ball far from it) around the step
/// that puts the ball on the Table II spot.
std::vector<Eigen::Vector2d> stepsToTry(const KickRequest& request,
                                        const Eigen::Vector2d& toTableIISpot) {
  const double side = rightLegSign(request);
  std::vector<Eigen::Vector2d> steps;
  for (const Eigen::Vector2d& cell : stepGrid()) {
    if (cell.norm() > 0.0) steps.emplace_back(cell.x(), side * cell.y());
  }
  if (farFromTableIISpot(toTableIISpot)) {
    for (const Eigen::Vector2d& step : stepsAroundTableIISpot(request, toTableIISpot)) {
      steps.push_back(step);
    }
  }
  return steps;
}

/// Where the robot would have to step for a refused kick to fit: the first step of
/// stepsToTry at which one of the shapes found here (or the two starts, or with `fromTable` the
/// table's start there) scores ≥ 0; failing that, far from the Table II spot, the step to it with
/// the shape searched anew there (or the table's) and verified at every tick. Empty when neither
/// fits.
std::optional<Eigen::Vector2d> suggestStep(const Searcher& search, const KickRequest& request,
                                           const std::vector<FoundShape>& found, bool fromTable) {
  const KickConfig& config = search.config;
  std::vector<KickShape> shapes;
  for (const auto& [shape, score] : found) shapes.push_back(shape);
  for (const KickShape& s : starts(config)) shapes.push_back(s);
  // The table's start there, tried first: it is the shape the search would start from.
  const auto tableStartAt = [&](const KickRequest& there) {
    return fromTable ? warmStart(config, rightLegTwin(there)) : std::nullopt;
  };
  const auto fitsAt = [&](const Eigen::Vector2d& step) {
    const KickRequest there = shifted(request, step);
    const auto fits = [&](const KickShape& shape) {
      return search.evaluate(there, shape, kSearchStride).kick.diagnostics.score >= 0.0;
    };
    if (const std::optional<KickShape> start = tableStartAt(there); start && fits(*start)) {
      return true;
    }
    return std::any_of(shapes.begin(), shapes.end(), fits);
  };
  const Eigen::Vector2d toSpot = stepToTableIISpot(request);
  for (const Eigen::Vector2d& step : stepsToTry(request, toSpot)) {
    if (fitsAt(step)) return step;
  }
  if (!farFromTableIISpot(toSpot)) return std::nullopt;
  // Far from here the shapes found here mean little: search the shape again at the step that
  // puts the ball on the Table II spot, and take it if it fits at every tick.
  const KickRequest there = shifted(request, toSpot);
  if (const std::optional<KickShape> start = tableStartAt(there);
      start && search.evaluate(there, *start, 1).ok()) {
    return toSpot;
  }
  Searcher again{search.body, config, there, search.stats, search.nominalContactSpeedMps};
  for (const KickShape& start : starts(config)) {
    const KickShape shape = again.climb(start, kEvaluationsAtStep).first;
    if (search.evaluate(there, shape, 1).ok()) return toSpot;
  }
  return std::nullopt;
}

/// The contact speed the config's via points give, which the search may not trade for margin
/// (the cubic's, so the same at any stride).
double nominalContactSpeedMps(const Searcher& search, const KickRequest& request) {
  return search.evaluate(request, defaultShape(search.config), kWarmStride)
      .kick.geometry.contactSpeedMps;
}

/// The cold search, verified on the request itself with the real, slightly asymmetric model;
/// refused, with the step that would let it fit.
/// A refused kick with where the robot would have to stand, in its message too.
KickPlanResult withStep(const Searcher& search, const KickRequest& request, KickPlanResult result,
                        const std::vector<FoundShape>& found, bool fromTable) {
  if (const std::optional<Eigen::Vector2d> step = suggestStep(search, request, found, fromTable)) {
    result.suggestedOffsetM = *step;
    result.offsetFound = true;
    result.message += fmt::format("; stepping by ({:+.2f}, {:+.2f}) m would let it fit",
                                  result.suggestedOffsetM.x(), result.suggestedOffsetM.y());
  } else {
    result.message +=
        "; no step tried (within 6 cm here or of the Table II ball spot) makes it fit";
  }
  return result;
}

/// The cold search, verified on the request itself with the real, slightly asymmetric model;
/// refused, with the step that would let it fit.
KickPlanResult planCold(Searcher& search, const KickRequest& request, bool fromTable) {
  search.stats.searchedCold = true;
  search.stride = kSearchStride;
  const std::vector<FoundShape> found = searchShapes(search);
  KickPlanResult result = verifyShapes(search, request, found);
  if (result.ok() || result.reason == KickRefusal::Geometry) return result;
  return withStep(search, request, std::move(result), found, fromTable);
}

/// From the table's start: the start itself verified at every tick (the blend moves with the
/// request, so its kick does too); if it fails, a few small steps at the warm stride and that
/// verified. No shape helps a ball inside the foot: that refusal is kept as it is.
KickPlanResult planWarm(Searcher& search, const KickRequest& request, const KickShape& start) {
  KickPlanResult warm = search.evaluate(request, start, 1);
  if (!warm.ok() && warm.reason != KickRefusal::Geometry &&
      warm.reason != KickRefusal::BallInFoot) {
    search.stride = kWarmStride;
    const KickShape climbed = search.climb(start, kWarmEvaluations, kWarmStepScale).first;
    warm = search.evaluate(request, climbed, 1);
  }
  return warm;
}

}  // namespace

Eigen::Vector2d tableIIBallSpot(model::Side kickingLeg) {
  return {kTableIIBallXM, kTableIIBallRightYM * (kickingLeg == model::Side::Right ? 1.0 : -1.0)};
}

std::vector<double> searchedValues(const KickShape& shape) {
  KickShape s = shape;
  std::vector<double> out;
  for (const Axis& a : kAxes) out.push_back(a.field(s));
  return out;
}

std::size_t searchedValueCount() { return kAxes.size(); }

namespace {

/// No kick reaches a ball farther than this from its leg's Table II spot: the farthest accepted
/// lie ≈ 0.11 m from it (x 0.26 m ahead; y 0.11 m outward are refused), docs/kick.md.
constexpr double kBeyondEveryKickM = 0.20;

/// The first step around the Table II spot's at which the table's kick plans (planWarm).
std::optional<Eigen::Vector2d> warmStepNear(const KickBody& body, const KickConfig& config,
                                            const KickRequest& request,
                                            const Eigen::Vector2d& toSpot) {
  for (const Eigen::Vector2d& step : stepsAroundTableIISpot(request, toSpot)) {
    const KickRequest there = shifted(request, step);
    const KickRequest twin = rightLegTwin(there);
    const std::optional<KickShape> start = warmStart(config, twin);
    if (!start) continue;
    KickSearchStats scratch;
    Searcher search{body, config, twin, scratch};
    search.nominalContactSpeedMps = nominalContactSpeedMps(search, there);
    if (planWarm(search, there, *start).ok()) return step;
  }
  return std::nullopt;
}

/// A ball far beyond every kick's reach, refused at once with the step nearest the one that puts
/// it on the Table II spot at which the table's kick plans: the shape searches take ≈ 1.5 s (a
/// minute under qemu) to say as much. Empty when the ball is nearer, or when no step around the
/// spot plans from the table (the full search then looks for one).
std::optional<KickPlanResult> beyondEveryKick(const KickBody& body, const KickConfig& config,
                                              const KickRequest& request) {
  const Eigen::Vector2d toSpot = stepToTableIISpot(request);
  if (toSpot.norm() <= kBeyondEveryKickM) return std::nullopt;
  const std::optional<Eigen::Vector2d> step = warmStepNear(body, config, request, toSpot);
  if (!step) return std::nullopt;
  KickPlanResult out = evaluateKick(body, config, request, defaultShape(config), kWarmStride);
  if (out.ok()) return std::nullopt;
  out.reason = KickRefusal::Unreachable;
  out.kick.trajectory = nullptr;
  out.message = fmt::format(
      "the ball at ({:.3f}, {:.3f}) is {:.2f} m from its leg's Table II spot, beyond every "
      "kick's reach ({:.2f} m); stepping by ({:+.2f}, {:+.2f}) m would let it fit",
      request.ballInRobotM.x(), request.ballInRobotM.y(), toSpot.norm(), kBeyondEveryKickM,
      step->x(), step->y());
  out.suggestedOffsetM = *step;
  out.offsetFound = true;
  return out;
}

KickPlanResult planAtItsSpeed(const KickBody& body, const KickConfig& config,
                              const KickRequest& request, KickSearchStats& stats) {
  // The shape is searched for the right-leg twin of the request, so that mirrored requests get
  // mirrored shapes, then verified on the request itself.
  const KickRequest twin = rightLegTwin(request);
  Searcher search{body, config, twin, stats};
  search.nominalContactSpeedMps = nominalContactSpeedMps(search, request);
  if (const std::optional<KickShape> start = warmStart(config, twin)) {
    KickPlanResult warm = planWarm(search, request, *start);
    if (warm.ok() || warm.reason == KickRefusal::Geometry) {
      stats.warmStarted = true;
      return warm;
    }
    if (warm.reason == KickRefusal::BallInFoot) {  // no shape helps: only a step does
      const std::vector<FoundShape> found{{*start, warm.kick.diagnostics.score}};
      return withStep(search, request, std::move(warm), found, true);
    }
  }
  return planCold(search, request, true);
}

}  // namespace

/// A pass may ask for up to this much above the fastest kick's contact speed (rounding).
constexpr double kPassSpeedSlack = 1e-6;

/// A pass may not ask for a faster swing than the config's fastest kick (its via points at t_k):
/// faster swings turned the physics body's support foot by 6–11° (docs/kick.md).
std::optional<KickPlanResult> passTooLong(const KickBody& body, const KickConfig& config,
                                          const KickRequest& request) {
  if (request.passDistanceM <= 0.0) return std::nullopt;
  KickRequest fastest = request;
  fastest.passDistanceM = 0.0;
  const double maxMps = evaluateKick(body, config, fastest, defaultShape(config), kWarmStride)
                            .kick.geometry.contactSpeedMps;
  const double needMps = config.ball.contactSpeedForMps(request.passDistanceM);
  if (maxMps <= 0.0 || needMps <= maxMps * (1.0 + kPassSpeedSlack)) return std::nullopt;
  KickPlanResult out;
  out.reason = KickRefusal::PassTooLong;
  out.message = fmt::format(
      "a pass of {:.2f} m needs {:.2f} m/s at contact, faster than the fastest kick's {:.2f} m/s; "
      "the longest pass is {:.2f} m (kick.yaml ball model)",
      request.passDistanceM, needMps, maxMps, config.ball.distanceM(maxMps));
  return out;
}

KickPlanResult planKick(const KickBody& body, const KickConfig& config, const KickRequest& request,
                        KickSearchStats& stats) {
  if (std::optional<KickPlanResult> refused = passTooLong(body, config, request)) {
    return std::move(*refused);
  }
  if (std::optional<KickPlanResult> far = beyondEveryKick(body, config, request)) {
    return std::move(*far);
  }
  // The fastest kick the requirements hold: the config's t_k first, then the slower ones.
  KickPlanResult fastest = planAtItsSpeed(body, config, request, stats);
  if (fastest.ok() || fastest.reason == KickRefusal::Geometry ||
      fastest.reason == KickRefusal::BallInFoot) {
    return fastest;
  }
  for (const double slowerS : config.slowerKickPhasesS) {
    KickConfig slower = config;
    slower.toContactS = slowerS;
    slower.afterContactS = slowerS;
    KickPlanResult r = planAtItsSpeed(body, slower, request, stats);
    if (r.ok()) return r;
  }
  return fastest;  // its refusal names what binds at full speed, and its step
}

KickPlanResult planKick(const KickBody& body, const KickConfig& config,
                        const KickRequest& request) {
  KickSearchStats stats;
  return planKick(body, config, request, stats);
}

KickPlanResult planKickColdStart(const KickBody& body, const KickConfig& config,
                                 const KickRequest& request, KickSearchStats& stats) {
  const KickRequest twin = rightLegTwin(request);
  Searcher search{body, config, twin, stats};
  search.nominalContactSpeedMps = nominalContactSpeedMps(search, request);
  return planCold(search, request, false);
}

KickPlanResult searchTwinFromColdStarts(const KickBody& body, const KickConfig& config,
                                        const KickRequest& request) {
  const KickRequest twin = rightLegTwin(request);
  KickSearchStats stats;
  Searcher search{body, config, twin, stats};
  search.nominalContactSpeedMps = nominalContactSpeedMps(search, twin);
  return verifyShapes(search, twin, searchShapes(search));
}

}  // namespace naokick::kick

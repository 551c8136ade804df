// The analytic leg IK against orocos-kdl's ChainIkSolverPos_LMA on the same chain (built from
// the same nao_v6.yaml numbers) and the same reachable targets: speed and accuracy.
//   build/release/bin/bench_leg_ik
// Counters: worst / mean sole position error (m), worst rotation error (rad), and for KDL how
// many solutions left the joint limits (KDL does not know them). The speed ratio is printed last.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <random>
#include <vector>

#include "naokick/model/joint_limits.hpp"
#include "naokick/model/leg_ik.hpp"
#include "naokick/model/rotation.hpp"

namespace {

namespace kin = naokick::model;
using kin::Side;

constexpr std::size_t kTargets = 1000;
constexpr Side kSide = Side::Left;

const kin::RobotModel& model() {
  static const kin::RobotModel m =
      kin::loadRobotModel(std::filesystem::path(NAOKICK_CONFIG_DIR) / "nao_v6.yaml");
  return m;
}

const naokick::model::JointLimits& limits() {
  static const auto l =
      naokick::model::loadJointLimits(std::filesystem::path(NAOKICK_CONFIG_DIR) / "joints.yaml");
  return l;
}

/// Reachable sole targets: FK of random joint vectors inside the limits, knee ≥ 0.05 rad.
const std::vector<Eigen::Isometry3d>& targets() {
  static const std::vector<Eigen::Isometry3d> t = [] {
    std::mt19937_64 rng(2024);
    std::vector<Eigen::Isometry3d> out;
    while (out.size() < kTargets) {
      kin::LegAngles q{};
      for (std::size_t i = 0; i < kin::kLegJointCount; ++i) {
        const auto& l = limits()[kin::lolaJoint(kSide, static_cast<kin::LegJoint>(i))];
        q[i] = std::uniform_real_distribution<double>(l.minRad, l.maxRad)(rng);
      }
      if (q[kin::index(kin::LegJoint::KneePitch)] < 0.05) continue;
      out.push_back(kin::soleInTorso(model(), kSide, q));
    }
    return out;
  }();
  return t;
}

KDL::Chain kdlLeg() {
  const kin::RobotModel& m = model();
  const Eigen::Vector3d hip = m.hipInTorsoM(kSide);
  const Eigen::Vector3d u = m.hipYawPitchAxisOf(kSide);
  KDL::Chain c;
  c.addSegment(KDL::Segment("hip_offset", KDL::Joint(KDL::Joint::None),
                            KDL::Frame(KDL::Vector(hip.x(), hip.y(), hip.z()))));
  c.addSegment(
      KDL::Segment("pelvis", KDL::Joint("HipYawPitch", KDL::Vector::Zero(),
                                        KDL::Vector(u.x(), u.y(), u.z()), KDL::Joint::RotAxis)));
  c.addSegment(KDL::Segment("hip", KDL::Joint(KDL::Joint::RotX)));
  c.addSegment(KDL::Segment("thigh", KDL::Joint(KDL::Joint::RotY),
                            KDL::Frame(KDL::Vector(0, 0, -m.thighLengthM))));
  c.addSegment(KDL::Segment("tibia", KDL::Joint(KDL::Joint::RotY),
                            KDL::Frame(KDL::Vector(0, 0, -m.tibiaLengthM))));
  c.addSegment(KDL::Segment("ankle", KDL::Joint(KDL::Joint::RotY)));
  c.addSegment(KDL::Segment("foot", KDL::Joint(KDL::Joint::RotX),
                            KDL::Frame(KDL::Vector(0, 0, -m.footHeightM))));
  return c;
}

KDL::Frame toKdl(const Eigen::Isometry3d& t) {
  const Eigen::Matrix3d& r = t.linear();
  return KDL::Frame(KDL::Rotation(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0),
                                  r(2, 1), r(2, 2)),
                    KDL::Vector(t.translation().x(), t.translation().y(), t.translation().z()));
}

struct Accuracy {
  double worstPositionM = 0.0;
  double sumPositionM = 0.0;
  double worstRotationRad = 0.0;
  int outsideLimits = 0;
  int failed = 0;
  void add(const Eigen::Isometry3d& target, const kin::LegAngles& q, bool ok) {
    const Eigen::Isometry3d reached = kin::soleInTorso(model(), kSide, q);
    const double e = (reached.translation() - target.translation()).norm();
    worstPositionM = std::max(worstPositionM, e);
    sumPositionM += e;
    worstRotationRad =
        std::max(worstRotationRad, kin::rotationAngleBetweenRad(reached.linear(), target.linear()));
    for (std::size_t i = 0; i < kin::kLegJointCount; ++i) {
      if (!limits()[kin::lolaJoint(kSide, static_cast<kin::LegJoint>(i))].contains(q[i])) {
        ++outsideLimits;
        break;
      }
    }
    if (!ok) ++failed;
  }
  void report(benchmark::State& state) const {
    state.counters["worst_pos_err_m"] = worstPositionM;
    state.counters["mean_pos_err_m"] = sumPositionM / static_cast<double>(kTargets);
    state.counters["worst_rot_err_rad"] = worstRotationRad;
    state.counters["outside_limits"] = outsideLimits;
    state.counters["failed"] = failed;
  }
};

double gAnalyticNsPerIk = 0.0;
double gKdlNsPerIk = 0.0;

template <typename Solve>
void timeAndMeasure(benchmark::State& state, Solve solve, double& nsPerIk) {
  const auto& t = targets();
  std::size_t i = 0;
  const auto start = std::chrono::steady_clock::now();
  for (auto _ : state) {
    benchmark::DoNotOptimize(solve(t[i]));
    i = (i + 1) % t.size();
  }
  const auto stop = std::chrono::steady_clock::now();
  nsPerIk = std::chrono::duration<double, std::nano>(stop - start).count() /
            static_cast<double>(state.iterations());
  state.counters["ik_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  Accuracy a;
  for (const auto& target : t) {
    const auto [q, ok] = solve(target);
    a.add(target, q, ok);
  }
  a.report(state);
}

void BM_AnalyticLegIk(benchmark::State& state) {
  auto solve = [](const Eigen::Isometry3d& target) {
    const kin::LegIkResult r = kin::solveLegIk(model(), limits(), kSide, target);
    return std::pair{r.anglesRad, r.reachable()};
  };
  timeAndMeasure(state, solve, gAnalyticNsPerIk);
}
BENCHMARK(BM_AnalyticLegIk);

void BM_KdlLmaLegIk(benchmark::State& state) {
  const KDL::Chain chain = kdlLeg();
  Eigen::Matrix<double, 6, 1> weights;
  weights << 1.0, 1.0, 1.0, 0.1, 0.1, 0.1;  // m and rad: the solver's documented default scale
  KDL::ChainIkSolverPos_LMA solver(chain, weights, 1e-12, 500, 1e-15);
  KDL::JntArray seed(6);
  seed(2) = -0.4;  // a bent-knee stand as the start for every target
  seed(3) = 0.8;
  seed(4) = -0.4;
  KDL::JntArray out(6);
  auto solve = [&](const Eigen::Isometry3d& target) {
    const int rc = solver.CartToJnt(seed, toKdl(target), out);
    kin::LegAngles q{};
    for (std::size_t i = 0; i < kin::kLegJointCount; ++i) q[i] = out(static_cast<unsigned>(i));
    return std::pair{q, rc >= 0};
  };
  timeAndMeasure(state, solve, gKdlNsPerIk);
}
BENCHMARK(BM_KdlLmaLegIk);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  if (gAnalyticNsPerIk > 0.0 && gKdlNsPerIk > 0.0) {
    std::printf(
        "speed ratio: analytic IK %.1f ns, KDL LMA %.1f ns per solve -> analytic is %.1fx faster\n",
        gAnalyticNsPerIk, gKdlNsPerIk, gKdlNsPerIk / gAnalyticNsPerIk);
  }
  return 0;
}

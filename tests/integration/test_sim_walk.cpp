// A short walk in the physics body, lockstep: naokick plans `--walk`, stands on the chest press
// and plays it against fakelola --sim. The robot must not fall, and the torso must go where the
// planned odometry says, roughly: the walk is open loop and its feet slip a little on the
// simulated carpet (docs/walk.md), so the guards are wide; they catch a walk that stumbles,
// goes nowhere or the wrong way.

#include <gtest/gtest.h>
#include <signal.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include "loop_run.hpp"

namespace naokick::test {
namespace {

using namespace std::chrono_literals;

struct SimWalkRun {
  nlohmann::json outcome;  // fakelola's
  nlohmann::json report;   // naokick's
};

/// Walks as `walk` (naokick's options) in the physics body: the stand (≈ 300 frames), the walk,
/// 150 more.
SimWalkRun walkInSim(const std::string& name, const std::vector<std::string>& walk, int frames,
                     const std::string& config = NAOKICK_CONFIG_DIR) {
  const fs::path dir = scratchDir(name);
  const fs::path sock = dir / "lola.sock";
  ChildProcess fake({NAOKICK_FAKELOLA, "--sim", "--lockstep", "--socket", sock.string(), "--ball",
                     "3,1.5", "--press-chest-at", "50", "--frames", std::to_string(frames),
                     "--outcome", (dir / "outcome.json").string(), "--config", config},
                    (dir / "fake.txt").string());
  if (!waitForSocket(sock, 10s)) ADD_FAILURE() << readText(dir / "fake.txt");
  std::vector<std::string> args{NAOKICK_BINARY,  "--lola",   sock.string(),
                                "--no-realtime", "--report", (dir / "nao.json").string(),
                                "--config",      config};
  args.insert(args.end(), walk.begin(), walk.end());
  ChildProcess nao(args, (dir / "nao.txt").string());
  const auto fakeExit = fake.waitFor(100s);
  EXPECT_TRUE(fakeExit.has_value()) << "fakelola did not finish";
  nao.signal(SIGTERM);
  EXPECT_TRUE(nao.waitFor(20s).has_value()) << readText(dir / "nao.txt");
  SimWalkRun run{readJsonFile(dir / "outcome.json"), readJsonFile(dir / "nao.json")};
  std::cout << name << " walk: " << run.outcome["walk"].dump()
            << "\nplanned: " << run.report["walk"].dump() << "\n";
  return run;
}

/// Walks `velocity` for `forS`, planned whole.
SimWalkRun walkInSim(const std::string& name, const std::string& velocity, const std::string& forS,
                     int frames, const std::string& config = NAOKICK_CONFIG_DIR) {
  return walkInSim(name, {"--walk", velocity, "--for", forS}, frames, config);
}

/// How far the torso went (x, y in m, yaw in deg) from the release to the last frame.
std::array<double, 3> moved(const SimWalkRun& run) {
  const auto& w = run.outcome["walk"];
  std::array<double, 3> d{};
  for (std::size_t i = 0; i < 3; ++i) {
    d[i] = w["torso_end"][i].get<double>() - w["torso_start"][i].get<double>();
  }
  return d;
}

/// The torso's move in its start frame (x, y in m, yaw in deg): what the odometry estimates.
std::array<double, 3> movedInStartFrame(const SimWalkRun& run) {
  const auto d = moved(run);
  const double yaw = run.outcome["walk"]["torso_start"][2].get<double>() * std::numbers::pi / 180;
  return {std::cos(yaw) * d[0] + std::sin(yaw) * d[1], -std::sin(yaw) * d[0] + std::cos(yaw) * d[1],
          d[2]};
}

/// naokick's odometry against the body's truth: the position within 10 % of the path walked
/// (issue 21's bound) and 1 cm; the heading within `headingShare` of the turn and 2°.
void expectOdometryNearTruth(const SimWalkRun& run, double headingShare) {
  const auto truth = movedInStartFrame(run);
  const auto& odo = run.report["odometry"]["torso"];
  const double pathM = run.outcome["walk"]["path_m"].get<double>();
  std::cout << "odometry " << run.report["odometry"].dump() << "\n";
  EXPECT_LT(std::hypot(odo[0].get<double>() - truth[0], odo[1].get<double>() - truth[1]),
            0.1 * pathM + 0.01);
  EXPECT_NEAR(odo[2].get<double>(), truth[2], headingShare * std::abs(truth[2]) + 2.0);
}

// Measured as this test was written (2021bae): forward 0.1 m/s for 3 s moved the torso 0.235 m of
// the planned 0.24 m, 0.15° of yaw, tilting at most 2.7°.
TEST(SimWalk, ForwardGoesWherePlannedAndStaysUp) {
  const SimWalkRun run = walkInSim("sim-walk-forward", "0.1,0,0", "2", 1100);
  EXPECT_FALSE(run.outcome["fell"].get<bool>());
  EXPECT_EQ(run.report["kicks_played"].get<int>(), 1) << "the walk was played";
  const double planned = run.report["walk"]["odometry"][0].get<double>();
  ASSERT_GT(planned, 0.1);
  const auto d = moved(run);
  EXPECT_GT(d[0], 0.7 * planned);
  EXPECT_LT(d[0], 1.3 * planned);
  EXPECT_LT(std::abs(d[1]), 0.05);
  EXPECT_LT(std::abs(d[2]), 8.0);
  EXPECT_LT(run.outcome["max_tilt_deg"].get<double>(), 10.0);
  expectOdometryNearTruth(run, 0.1);
  // The walk's record has the fall and the feet's slips while they bore weight; a foot skating
  // centimetres would be a body that no longer carries the walk.
  const auto& w = run.outcome["walk"];
  EXPECT_FALSE(w["fell"].get<bool>());
  for (const char* foot : {"left", "right"}) {
    const double slip = w["slip_m"][foot].get<double>();
    EXPECT_GE(w["max_slip_step_m"][foot].get<double>(), 0.0) << foot;
    EXPECT_LE(w["max_slip_step_m"][foot].get<double>(), slip) << foot;
    EXPECT_LT(slip, 0.02) << foot;
    EXPECT_GT(w["bearing_ticks"][foot].get<int>(), 0) << foot;
  }
}

// Measured as this test was written (2021bae): turning at 0.5 rad/s for 4 s turned the torso 99.5°
// of the planned 97.4°.
TEST(SimWalk, TurningOnTheSpotTurnsAsPlanned) {
  const SimWalkRun run = walkInSim("sim-walk-turn", "0,0,0.5", "2", 1100);
  EXPECT_FALSE(run.outcome["fell"].get<bool>());
  const double planned = run.report["walk"]["odometry"][2].get<double>();
  ASSERT_GT(planned, 20.0);
  const auto d = moved(run);
  EXPECT_GT(d[2], 0.7 * planned);
  EXPECT_LT(d[2], 1.3 * planned);
  EXPECT_LT(std::hypot(d[0], d[1]), 0.08);
  // The gyro's heading falls ≈ 12 % short in a commanded turn (docs/walk.md, "Odometry").
  expectOdometryNearTruth(run, 0.2);
}

// A walk changed on the way (naokick --walk-changes: the planning thread's continuation, taken by
// the tick on a step boundary): forward at 0.1 m/s, then from 2.5 s turning at 0.5 rad/s.
// Measured as this test was written: forward 0.20 m, turned 52.8° of the planned 0.21 m and
// 51.6°; the odometry turned 46.5° (the sampled gyro reads turns short, docs/walk.md).
TEST(SimWalk, AVelocityChangedOnTheWayIsWalked) {
  const SimWalkRun run = walkInSim("sim-walk-changes",
                                   {"--walk-changes", "0:0.1,0,0;2.5:0,0,0.5", "--for", "5"}, 1200);
  EXPECT_FALSE(run.outcome["fell"].get<bool>());
  const auto& steering = run.report["walk_steering"];
  std::cout << "steering: " << steering["continuations"].dump() << "\n";
  EXPECT_EQ(steering["continuations"]["taken_by_module"].get<int>(), 1);
  EXPECT_EQ(steering["continuations"]["not_joining"].get<int>(), 0);
  EXPECT_EQ(run.report["kicks_played"].get<int>(), 1) << "one walk, continued";
  EXPECT_EQ(run.report["safety"]["clamped"].get<int>(), 0);
  const auto& planned = steering["planned_odometry"];
  const auto d = movedInStartFrame(run);
  EXPECT_GT(d[0], 0.6 * planned[0].get<double>());
  EXPECT_GT(planned[2].get<double>(), 30.0);
  EXPECT_GT(d[2], 0.7 * planned[2].get<double>());
  EXPECT_LT(d[2], 1.3 * planned[2].get<double>());
  expectOdometryNearTruth(run, 0.2);
}

/// The shipped config with physics.yaml's gyro sending the frame's mean rate.
std::string configWithFrameMeanGyro(const std::string& name) {
  const fs::path config = scratchDir(name) / "config";
  fs::copy(NAOKICK_CONFIG_DIR, config, fs::copy_options::recursive);
  std::string yaml = readText(config / "physics.yaml");
  const std::string from = "gyro_frame_mean: false";
  const std::size_t at = yaml.find(from);
  EXPECT_NE(at, std::string::npos) << "physics.yaml has no gyro_frame_mean: false";
  if (at != std::string::npos) yaml.replace(at, from.size(), "gyro_frame_mean: true");
  std::ofstream(config / "physics.yaml") << yaml;
  return config.string();
}

// Measured as this test was written: the same turn's heading by the odometry 47.39° against the
// body's 47.39° with the frame's mean rate (with the sample: 41.4° against 47.2°).
TEST(SimWalk, WithTheFrameMeanGyroTheOdometryTurnsAsTheBodyDoes) {
  const std::string config = configWithFrameMeanGyro("sim-walk-turn-mean-gyro");
  const SimWalkRun run = walkInSim("sim-walk-turn-mean", "0,0,0.5", "2", 1100, config);
  EXPECT_FALSE(run.outcome["fell"].get<bool>());
  ASSERT_GT(moved(run)[2], 20.0);
  expectOdometryNearTruth(run, 0.03);
}

}  // namespace
}  // namespace naokick::test

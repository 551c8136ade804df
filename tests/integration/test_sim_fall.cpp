// A fall in the physics body (docs/safety.md): naokick stands on the chest press, fakelola
// --sim pushes the torso forward hard enough to topple it, and naokick must see the fall from
// the IMU, stop, put the head back and the arms in with soft legs, then let go and finish.
// And fakelola's pushes themselves (--push-at, docs/physics.md "Pushes"): a bad spec refused by
// name, a hard push from the side felling the standing robot and a small one not, each in the
// outcome, with the feet's slips.

#include <gtest/gtest.h>
#include <signal.h>

#include <string>
#include <vector>

#include "loop_run.hpp"

namespace naokick::test {
namespace {

using namespace std::chrono_literals;

TEST(SimFall, APushedRobotFallsSafeThenGoesLimpAndNaokickFinishes) {
  const fs::path dir = scratchDir("sim-fall");
  const fs::path sock = dir / "lola.sock";
  ChildProcess fake(
      {NAOKICK_FAKELOLA, "--sim", "--lockstep", "--socket", sock.string(), "--ball", "1.0,0",
       "--press-chest-at", "50", "--push", "450,60,0", "--frames", "1200", "--exit-on-disconnect",
       "--outcome", (dir / "outcome.json").string(), "--config", NAOKICK_CONFIG_DIR},
      (dir / "fake.txt").string());
  ASSERT_TRUE(waitForSocket(sock, 10s)) << readText(dir / "fake.txt");
  ChildProcess nao({NAOKICK_BINARY, "--lola", sock.string(), "--no-realtime", "--report",
                    (dir / "nao.json").string(), "--config", NAOKICK_CONFIG_DIR},
                   (dir / "nao.txt").string());
  const auto naoExit = nao.waitFor(100s);
  ASSERT_TRUE(naoExit.has_value()) << "naokick did not finish after the fall";
  ASSERT_TRUE(fake.waitFor(20s).has_value()) << readText(dir / "fake.txt");

  const auto out = readJsonFile(dir / "outcome.json");
  const auto nrep = readJsonFile(dir / "nao.json");
  std::cout << "outcome: " << out.dump() << "\nmotion_safety: " << nrep["motion_safety"].dump()
            << "\n";
  EXPECT_TRUE(out["fell"].get<bool>()) << "the push did not topple the body";
  const auto& safety = nrep["motion_safety"];
  EXPECT_EQ(safety["falls"].get<int>(), 1);
  EXPECT_EQ(safety["safety_stop"].get<std::string>(), "fall");
  EXPECT_EQ(safety["implausible_frames"].get<int>(), 0) << "a fall is no implausible frame";
  EXPECT_EQ(nrep["final_state"].get<std::string>(), "done");
  EXPECT_EQ(nrep["final_max_stiffness"].get<double>(), 0.0);
  EXPECT_EQ(nrep["safety"]["clamped"].get<int>(), 0);
}

TEST(SimPush, ABadPushAtIsRefusedAtStartNamingIt) {
  const fs::path dir = scratchDir("sim-push-bad");
  const std::vector<std::string> bad = {"4.5:60",    "4.5",           "soon:60,0",
                                        "-1:60,0",   "4.5:60,0:-0.1", "4.5:60,0:0",
                                        "4.5:250,0", "4.5:60,x",      "4.5:60,0:0.1:2"};
  for (const std::string& spec : bad) {
    const fs::path log = dir / "fake.txt";
    ChildProcess fake({NAOKICK_FAKELOLA, "--sim", "--lockstep", "--socket",
                       (dir / "lola.sock").string(), "--push-at", "1:10,0", "--push-at", spec,
                       "--frames", "10", "--config", NAOKICK_CONFIG_DIR},
                      log.string());
    const auto code = fake.waitFor(20s);
    ASSERT_TRUE(code.has_value()) << spec << ": fakelola did not stop";
    EXPECT_EQ(*code, 2) << spec;
    const std::string text = readText(log);
    EXPECT_NE(text.find("--push-at '" + spec + "'"), std::string::npos) << text;
    EXPECT_EQ(text.find("serving"), std::string::npos) << spec << ": served anyway";
  }
}

struct PushedStand {
  nlohmann::json outcome;  // fakelola's
  nlohmann::json report;   // naokick's
};

/// naokick stands (up by frame 300, 3.6 s) and fakelola pushes it as `pushAt` says; fakelola
/// stops after `frames` or when naokick has finished after a fall.
PushedStand standAndPush(const std::string& name, const std::string& pushAt, int frames) {
  const fs::path dir = scratchDir(name);
  const fs::path sock = dir / "lola.sock";
  ChildProcess fake({NAOKICK_FAKELOLA, "--sim", "--lockstep", "--socket", sock.string(), "--ball",
                     "1.0,0", "--press-chest-at", "50", "--push-at", pushAt, "--frames",
                     std::to_string(frames), "--exit-on-disconnect", "--outcome",
                     (dir / "outcome.json").string(), "--config", NAOKICK_CONFIG_DIR},
                    (dir / "fake.txt").string());
  if (!waitForSocket(sock, 10s)) ADD_FAILURE() << readText(dir / "fake.txt");
  ChildProcess nao({NAOKICK_BINARY, "--lola", sock.string(), "--no-realtime", "--report",
                    (dir / "nao.json").string(), "--config", NAOKICK_CONFIG_DIR},
                   (dir / "nao.txt").string());
  EXPECT_TRUE(fake.waitFor(100s).has_value()) << readText(dir / "fake.txt");
  nao.signal(SIGTERM);  // still standing if the push did not fell it
  EXPECT_TRUE(nao.waitFor(20s).has_value()) << readText(dir / "nao.txt");
  PushedStand run{readJsonFile(dir / "outcome.json"), readJsonFile(dir / "nao.json")};
  std::cout << name << ": fell " << run.outcome["fell"] << " at " << run.outcome["fell_at_s"]
            << ", pushes " << run.outcome["pushes"].dump() << "\nwalk "
            << run.outcome["walk"].dump() << "\n";
  return run;
}

void expectPushRecorded(const nlohmann::json& push, double atS, double fy, double durationS) {
  EXPECT_DOUBLE_EQ(push["t_s"].get<double>(), atS);
  EXPECT_DOUBLE_EQ(push["force_n"][0].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(push["force_n"][1].get<double>(), fy);
  EXPECT_DOUBLE_EQ(push["duration_s"].get<double>(), durationS);
  EXPECT_NEAR(push["impulse_ns"].get<double>(), fy * durationS, 1e-9);
  EXPECT_NEAR(push["applied_s"].get<double>(), durationS, 1e-6) << "the whole push acted";
}

// Measured as this test was written: 60 N for 0.2 s (12 N·s) to the left at 4.5 s toppled the
// standing body at 4.72 s; 10 N for 0.1 s (1 N·s) tilted it 0.6°.
TEST(SimPush, AHardPushFromTheSideFellsTheStandingRobot) {
  const PushedStand run = standAndPush("sim-push-hard", "4.5:0,60:0.2", 900);
  ASSERT_EQ(run.outcome["pushes"].size(), 1u);
  expectPushRecorded(run.outcome["pushes"][0], 4.5, 60.0, 0.2);
  EXPECT_TRUE(run.outcome["fell"].get<bool>()) << "a 12 N·s push did not topple the body";
  EXPECT_GT(run.outcome["fell_at_s"].get<double>(), 4.5) << "it fell before the push";
  EXPECT_TRUE(run.outcome["walk"]["fell"].get<bool>()) << "the walk's record misses the fall";
  EXPECT_EQ(run.report["motion_safety"]["falls"].get<int>(), 1);
}

TEST(SimPush, ASmallPushLeavesItStandingOnSolesThatDoNotSlip) {
  const PushedStand run = standAndPush("sim-push-small", "4.5:0,10", 600);
  ASSERT_EQ(run.outcome["pushes"].size(), 1u);
  expectPushRecorded(run.outcome["pushes"][0], 4.5, 10.0, 0.1);
  EXPECT_FALSE(run.outcome["fell"].get<bool>());
  EXPECT_FALSE(run.outcome["walk"]["fell"].get<bool>());
  EXPECT_DOUBLE_EQ(run.outcome["walk"]["fell_at_s"].get<double>(), -1.0);
  const auto& w = run.outcome["walk"];
  for (const char* foot : {"left", "right"}) {
    const double slip = w["slip_m"][foot].get<double>();
    const double step = w["max_slip_step_m"][foot].get<double>();
    EXPECT_GE(step, 0.0) << foot;
    EXPECT_LE(step, slip) << foot;
    EXPECT_LT(slip, 0.001) << foot << ": a standing sole slid";
    // Both soles carry the stand from the release (≈ 1.3 s) to the end (7.2 s).
    EXPECT_GT(w["bearing_ticks"][foot].get<int>(), 400) << foot;
  }
}

}  // namespace
}  // namespace naokick::test

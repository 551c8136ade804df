// The paper's Table II kick in the physics body: naokick plans it from the ball and target it
// is given, stands on the chest press and plays it against fakelola --sim in lockstep (one
// 12 ms frame per reply: the same result on a busy machine). The robot must not fall and the
// ball must roll within ±3° of the planned θ (the paper's real robot: 19.07° ± 1.16° against
// 19.36°), and the same for a straight kick. fakelola stops after 900 frames (10.8 s: the kick,
// the ball's roll, standing), before any sit-down; naokick is then stopped with SIGTERM. A last
// test stands and sits without a kick.

#include <gtest/gtest.h>
#include <signal.h>

#include <cmath>

#include "loop_run.hpp"

namespace naokick::test {
namespace {

using namespace std::chrono_literals;

struct SimKickRun {
  nlohmann::json outcome;  // fakelola's
  nlohmann::json report;   // naokick's
  nlohmann::json server;   // fakelola's report
};

/// One kick of `ball` toward `target` in the physics body, lockstep, 900 frames.
SimKickRun kickInSim(const std::string& name, const std::string& ball, const std::string& target) {
  const fs::path dir = scratchDir(name);
  const fs::path sock = dir / "lola.sock";
  ChildProcess fake(
      {NAOKICK_FAKELOLA, "--sim", "--lockstep", "--socket", sock.string(), "--ball", ball,
       "--press-chest-at", "50", "--frames", "900", "--outcome", (dir / "outcome.json").string(),
       "--report", (dir / "fake.json").string(), "--config", NAOKICK_CONFIG_DIR},
      (dir / "fake.txt").string());
  if (!waitForSocket(sock, 10s)) {
    ADD_FAILURE() << readText(dir / "fake.txt");
  }
  ChildProcess nao(
      {NAOKICK_BINARY, "--lola", sock.string(), "--kick-ball", ball, "--kick-target", target,
       "--no-realtime", "--report", (dir / "nao.json").string(), "--config", NAOKICK_CONFIG_DIR},
      (dir / "nao.txt").string());
  const auto fakeExit = fake.waitFor(100s);
  EXPECT_TRUE(fakeExit.has_value()) << "fakelola did not finish 900 frames";
  if (fakeExit) {
    EXPECT_EQ(*fakeExit, 0) << readText(dir / "fake.txt");
  }
  nao.signal(SIGTERM);
  EXPECT_TRUE(nao.waitFor(20s).has_value()) << readText(dir / "nao.txt");
  SimKickRun run{readJsonFile(dir / "outcome.json"), readJsonFile(dir / "nao.json"),
                 readJsonFile(dir / "fake.json")};
  std::cout << name << " outcome: " << run.outcome.dump() << "\n";
  return run;
}

/// The ball's speeds a kick must reach: as it left the foot (the impact's, the figure),
/// and rolling (fitted 0.05–0.15 s after the contact, once it no longer slides).
struct MinBallSpeeds {
  double afterContactMps;
  double rollingMps;
};

/// The checks every kick must pass: planned, played once, standing, the ball rolled within
/// `toleranceDeg` of θ at least as fast as `min`. Returns θ.
double expectKickAlongTheta(const SimKickRun& run, double toleranceDeg, MinBallSpeeds min) {
  const auto& out = run.outcome;
  const auto& kick = run.report["kick"];
  EXPECT_TRUE(kick["accepted"].get<bool>()) << kick.dump();
  const double theta = kick.value("theta_deg", 0.0);
  EXPECT_EQ(run.report["kicks_played"].get<int>(), 1);
  EXPECT_TRUE(out["released"].get<bool>());
  EXPECT_FALSE(out["fell"].get<bool>()) << "max tilt " << out["max_tilt_deg"];
  EXPECT_TRUE(out["ball"]["kicked"].get<bool>());
  EXPECT_NEAR(out["ball"]["direction_deg"].get<double>(), theta, toleranceDeg);
  EXPECT_GT(out["ball"]["speed_mps"].get<double>(), min.rollingMps);
  // The foot's impulse on the ball is what sets it rolling: it must point the way the ball
  // went (the roll after it turns the ball by a few tenths at most), and carry the ball's
  // momentum (0.055 kg; friction with the floor takes a little of it before the fit).
  const auto& impact = out["impact"];
  EXPECT_TRUE(impact.is_object()) << "no contact of the feet with the ball was recorded";
  if (impact.is_object()) {
    EXPECT_NEAR(impact["impulse_deg"].get<double>(), out["ball"]["direction_deg"].get<double>(),
                1.5);
    EXPECT_GT(impact["impulse_ns"].get<double>(), 0.055 * out["ball"]["speed_mps"].get<double>());
    EXPECT_GT(impact["ball_speed_after_contact_mps"].get<double>(), min.afterContactMps);
  }
  EXPECT_EQ(run.server["missed_cycles"].get<int>(), 0) << "lockstep waits for every reply";
  return theta;
}

// The speeds guarded: these kicks (the ball placed exactly, lockstep) leave the foot at 0.97,
// 0.88 and 0.88 m/s and roll at 0.78, 0.66 and 0.71 m/s (b1f7e79, the 7-tick swing with the
// servo lead, docs/kick.md). The guards sit about 10 % below. They catch a slower swing (the
// 13-tick one rolled the ball at 0.43 m/s), not the lead's gain: at one exact placement that is
// inside a kick's spread (without the lead these leave the foot at 0.92, 0.91 and 0.95 m/s).
// Not the 1.2 m/s: no kick reaches it with the ball placed exactly (docs/kick.md).
TEST(SimKick, TableTwoStaysUpAndRollsTheBallAlongTheta) {
  const SimKickRun run = kickInSim("sim-kick", "0.15,-0.05", "2,0.6");
  EXPECT_NEAR(expectKickAlongTheta(run, 3.0, {.afterContactMps = 0.85, .rollingMps = 0.70}), 19.36,
              0.01);
}

// Straight ahead (θ = 0): the ball is met by the tip of the foot, where the contour is
// flattest. With MuJoCo's default soft contact the foot pushed the ball along for 70 ms and it
// rolled off at 8° (with the 0.10 s kick phase that is now 0.15 s); the impact is hard now
// (physics.yaml ball.foot_contact_*).
TEST(SimKick, StraightAheadIsMetByTheTipAndRollsStraight) {
  const SimKickRun run = kickInSim("sim-kick-straight", "0.15,-0.05", "2,-0.05");
  EXPECT_NEAR(expectKickAlongTheta(run, 3.0, {.afterContactMps = 0.78, .rollingMps = 0.58}), 0.0,
              0.01);
}

// The paper's p_Ty = +0.35 (θ 14.47°). With the balance's gains at 1.0 and 0.05 s its loop (the
// torso tilt against the planned pose, seen 3 frames late) rang at 11 Hz and swung the kicking
// foot 5–11 mm sideways before the contact: the ball rolled at 8.1°. Smooth at 0.7 and 0.02 s.
TEST(SimKick, ToTheLeftThroughTheBalanceRollsAlongTheta) {
  const SimKickRun run = kickInSim("sim-kick-left", "0.15,-0.05", "1.7,0.35");
  EXPECT_NEAR(expectKickAlongTheta(run, 3.0, {.afterContactMps = 0.78, .rollingMps = 0.62}), 14.47,
              0.01);
}

// The whole life of the module without a kick: stand on the chest press, then (--once) sit down
// through the crouch and ramp the stiffness to 0. The physics body must stay on its feet
// throughout: a straight joint-space move to the real robot's sitting pose tipped it over
// forward (5.5 s, docs/physics.md). Then naokick exits, and LoLA holds its last command: limp.
// fakelola goes on simulating 3 s of that (--after-client-s). The limp body, left in the crouch,
// tips over forward 1.5 s later in the physics body (docs/physics.md, "After the module has
// gone"): an open fault of the sit-down, reported here, not yet asserted away.
TEST(SimSitDown, StandThenSitStaysOnItsFeet) {
  const fs::path dir = scratchDir("sim-sit");
  const fs::path sock = dir / "lola.sock";
  ChildProcess fake(
      {NAOKICK_FAKELOLA, "--sim", "--lockstep", "--socket", sock.string(), "--ball", "1.0,0",
       "--press-chest-at", "50", "--frames", "1500", "--exit-on-disconnect", "--after-client-s",
       "3", "--outcome", (dir / "outcome.json").string(), "--config", NAOKICK_CONFIG_DIR},
      (dir / "fake.txt").string());
  ASSERT_TRUE(waitForSocket(sock, 10s)) << readText(dir / "fake.txt");
  ChildProcess nao({NAOKICK_BINARY, "--lola", sock.string(), "--once", "--no-realtime", "--report",
                    (dir / "nao.json").string(), "--config", NAOKICK_CONFIG_DIR},
                   (dir / "nao.txt").string());
  const auto naoExit = nao.waitFor(100s);
  ASSERT_TRUE(naoExit.has_value()) << "naokick did not stand, sit and finish";
  EXPECT_EQ(*naoExit, 0) << readText(dir / "nao.txt");
  ASSERT_TRUE(fake.waitFor(20s).has_value()) << readText(dir / "fake.txt");

  const auto out = readJsonFile(dir / "outcome.json");
  const auto nrep = readJsonFile(dir / "nao.json");
  std::cout << "outcome: " << out.dump() << "\n";
  EXPECT_EQ(nrep["final_state"].get<std::string>(), "done") << nrep.dump();
  EXPECT_TRUE(out["released"].get<bool>());
  // While naokick ran; what the limp body did after it had gone is reported apart.
  EXPECT_FALSE(out["fell"].get<bool>()) << "fell at " << out["fell_at_s"];
  EXPECT_LT(out["max_tilt_deg"].get<double>(), 25.0) << "the crouch leans the torso 17 deg";
  const auto& limp = out["without_client"];
  ASSERT_TRUE(limp.is_object()) << "fakelola did not go on after naokick had gone";
  EXPECT_NEAR(limp["simulated_s"].get<double>(), 3.0, 0.012);
  std::cout << "limp after naokick: " << limp.dump() << "\n";
}

// --kicks: one process plays the kick three times, standing between them, then sits and exits
// (scripts/soak does it 200 times and watches the memory). The module plays a trajectory once
// per pointer, so a wrong alternation would play it once and wait for ever. Only the first kick
// meets the ball: the body does not put it back.
TEST(SimKick, ThreeKicksInOneRunAreAllPlayedAndTheBodyStands) {
  const fs::path dir = scratchDir("sim-kicks");
  const fs::path sock = dir / "lola.sock";
  ChildProcess fake({NAOKICK_FAKELOLA, "--sim", "--lockstep", "--socket", sock.string(), "--ball",
                     "0.15,-0.05", "--exit-on-disconnect", "--outcome",
                     (dir / "outcome.json").string(), "--config", NAOKICK_CONFIG_DIR},
                    (dir / "fake.txt").string());
  ASSERT_TRUE(waitForSocket(sock, 10s)) << readText(dir / "fake.txt");
  ChildProcess nao({NAOKICK_BINARY, "--lola", sock.string(), "--stand", "--once", "--kick-ball",
                    "0.15,-0.05", "--kick-target", "2,0.6", "--kicks", "3", "--no-realtime",
                    "--report", (dir / "nao.json").string(), "--config", NAOKICK_CONFIG_DIR},
                   (dir / "nao.txt").string());
  const auto naoExit = nao.waitFor(100s);
  ASSERT_TRUE(naoExit.has_value()) << "naokick did not play three kicks and sit\n"
                                   << readText(dir / "nao.txt");
  EXPECT_EQ(*naoExit, 0) << readText(dir / "nao.txt");
  ASSERT_TRUE(fake.waitFor(20s).has_value()) << readText(dir / "fake.txt");
  const auto nrep = readJsonFile(dir / "nao.json");
  const auto out = readJsonFile(dir / "outcome.json");
  EXPECT_EQ(nrep["kicks_played"].get<int>(), 3) << nrep.dump();
  EXPECT_EQ(nrep["fault"], "none");
  EXPECT_EQ(nrep["final_state"], "done");
  EXPECT_EQ(nrep["safety"]["clamped"].get<int>(), 0);
  EXPECT_FALSE(out["fell"].get<bool>()) << "fell at " << out["fell_at_s"];
  EXPECT_TRUE(out["ball"]["kicked"].get<bool>());
}

// Without --exit-on-disconnect fakelola would wait for the next client and never simulate the
// time after one: the option is refused by name instead of doing nothing.
TEST(SimSitDown, AfterTheClientNeedsExitOnDisconnect) {
  const fs::path dir = scratchDir("sim-after-client-alone");
  ChildProcess fake(
      {NAOKICK_FAKELOLA, "--sim", "--lockstep", "--socket", (dir / "lola.sock").string(),
       "--after-client-s", "3", "--config", NAOKICK_CONFIG_DIR},
      (dir / "fake.txt").string());
  const auto exit = fake.waitFor(10s);
  ASSERT_TRUE(exit.has_value()) << "fakelola served instead of refusing";
  EXPECT_NE(*exit, 0);
  EXPECT_NE(readText(dir / "fake.txt").find("--after-client-s requires --exit-on-disconnect"),
            std::string::npos)
      << readText(dir / "fake.txt");
}

}  // namespace
}  // namespace naokick::test

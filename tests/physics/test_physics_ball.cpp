// The ball on the carpet and on the foot: the rolling deceleration physics.yaml states is the
// one the body's ball has (the conversion to MuJoCo's rolling friction counts the ball's
// inertia), and a stated foot restitution is the contact damping that gives it.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "../unit/temp_config_dir.hpp"
#include "naokick/physics/physics_config.hpp"
#include "naokick/physics/sim_body.hpp"
#include "naokick/physics/sim_scene.hpp"
#include "naokick/physics/sim_source.hpp"

namespace naokick::physics {
namespace {

/// The ball set rolling at `speedMps` along x, 1 m in front of the standing robot: its mean
/// deceleration between 0.1 s and 0.8 s (the roll settled, still rolling), m/s².
double measuredDeceleration(const SimScene& scene, double speedMps) {
  SimBody body(scene.mjcf, scene.physics, scene.limits, scene.robot.motors);
  body.reset(scene.stand, {1.0, 0.0});
  lola::JointArray<float> q{}, stiff{};
  for (std::size_t i = 0; i < q.size(); ++i) {
    q[i] = static_cast<float>(scene.stand.jointsRad[i]);
    stiff[i] = 1.0F;
  }
  body.setServoCommand(q, stiff);
  body.setBallRolling({speedMps, 0.0});
  for (int k = 0; k < 8; ++k) body.stepFrame();
  const double t1 = body.timeS(), v1 = body.ballVelocityMps().head<2>().norm();
  for (int k = 0; k < 58; ++k) body.stepFrame();
  const double t2 = body.timeS(), v2 = body.ballVelocityMps().head<2>().norm();
  EXPECT_GT(v2, 0.3) << "still rolling at the end of the window";
  EXPECT_LT(std::abs(body.ballVelocityMps().y()), 0.01) << "rolled straight";
  return (v1 - v2) / (t2 - t1);
}

TEST(PhysicsBall, RollsAtTheStatedDeceleration) {
  const SimScene scene = loadSimScene(NAOKICK_CONFIG_DIR);
  const double a = scene.physics.ballRollingDecelerationMps2;
  EXPECT_DOUBLE_EQ(a, 0.30);
  // μ_r = a r (1 + 2/3) / g: without the inertia's 5/3 the ball would slow at 0.18 m/s².
  EXPECT_NEAR(scene.physics.ballRollingFrictionM(), 0.30 * 0.0325 * 5.0 / 3.0 / 9.81, 1e-12);
  EXPECT_NE(scene.mjcf.find("condim=\"6\""), std::string::npos) << "rolling friction needs 6";
  EXPECT_NEAR(measuredDeceleration(scene, 1.0), a, 0.15 * a);
}

TEST(PhysicsBall, AnotherStatedDecelerationIsTheBallsToo) {
  test::TempConfigDir dir;
  ASSERT_TRUE(dir.replace("physics.yaml", "ball_rolling_deceleration_mps2: 0.30",
                          "ball_rolling_deceleration_mps2: 0.60"));
  const SimScene scene = loadSimScene(dir.path());
  EXPECT_NEAR(measuredDeceleration(scene, 1.0), 0.60, 0.15 * 0.60);
}

TEST(PhysicsBall, AStatedRestitutionIsTheContactsDampingRatio) {
  PhysicsConfig c;
  c.footBallRestitution = 0.0;
  EXPECT_DOUBLE_EQ(c.footBallDampingRatio(), 1.0);
  for (const double e : {0.05, 0.3, 0.5, 0.8}) {
    c.footBallRestitution = e;
    const double z = c.footBallDampingRatio();
    ASSERT_GT(z, 0.0);
    ASSERT_LT(z, 1.0);
    // A spring–damper's rebound over approach speed after its half period.
    EXPECT_NEAR(std::exp(-z * std::numbers::pi / std::sqrt(1.0 - z * z)), e, 1e-12) << e;
  }
  test::TempConfigDir dir;
  ASSERT_TRUE(dir.replace("physics.yaml", "foot_restitution: 0.0", "foot_restitution: 0.5"));
  const SimScene scene = loadSimScene(dir.path());
  EXPECT_NE(scene.mjcf.find(R"(solref="0.009282)"), std::string::npos);
  EXPECT_NE(scene.mjcf.find(R"( 0.2154)"), std::string::npos)
      << "ζ(0.5) = ln 2 / √(π² + ln² 2) = 0.2155, τ = 0.002 / ζ";
}

/// The ball rolled at 1 m/s into the standing robot's right foot front: its speed away from
/// the foot one frame after the contact, over its speed towards it.
double reboundRatio(const SimScene& scene) {
  SimBody body(scene.mjcf, scene.physics, scene.limits, scene.robot.motors);
  body.reset(scene.stand, {0.30, -0.05});
  lola::JointArray<float> q{}, stiff{};
  for (std::size_t i = 0; i < q.size(); ++i) {
    q[i] = static_cast<float>(scene.stand.jointsRad[i]);
    stiff[i] = 1.0F;
  }
  body.setServoCommand(q, stiff);
  body.setBallRolling({-1.0, 0.0});
  double lastS = -1.0;
  for (int k = 0; k < 100; ++k) {
    body.stepFrame();
    const BallImpact& i = body.ballImpact();
    if (i.lastS >= 0.0 && i.lastS == lastS) break;  // a frame without contact after one
    lastS = i.lastS;
  }
  EXPECT_GE(lastS, 0.0) << "the ball met the foot";
  return body.ballVelocityMps().x() / 1.0;
}

TEST(PhysicsBall, TheFootBouncesTheBallAtTheStatedRestitution) {
  const SimScene inelastic = loadSimScene(NAOKICK_CONFIG_DIR);
  EXPECT_LT(reboundRatio(inelastic), 0.2);  // 0.12: the servo-held foot gives a little back
  test::TempConfigDir dir;
  ASSERT_TRUE(dir.replace("physics.yaml", "foot_restitution: 0.0", "foot_restitution: 0.5"));
  EXPECT_NEAR(reboundRatio(loadSimScene(dir.path())), 0.5, 0.15);  // 0.55
}

// fakelola --target: the outcome says how far the target was from the ball's rest, whether the
// ball rolled as far, and how far from the target it ended.
TEST(PhysicsOutcome, TheTargetsReachIsInTheJson) {
  SimOutcome o;
  o.ball.kicked = true;
  o.ball.restXyM = {0.15, -0.05};
  o.ball.finalXyM = {0.45, 0.05};
  o.ball.distanceM = (o.ball.finalXyM - o.ball.restXyM).norm();
  EXPECT_TRUE(toJson(o)["target"].is_null());
  o.targetM = Eigen::Vector2d(2.0, 0.6);
  const nlohmann::json t = toJson(o)["target"];
  EXPECT_NEAR(t["target_distance_m"].get<double>(), std::hypot(1.85, 0.65), 1e-12);
  EXPECT_EQ(t["reached_target"], false);
  EXPECT_NEAR(t["stop_to_target_m"].get<double>(), std::hypot(1.55, 0.55), 1e-12);
  o.ball.finalXyM = {2.2, 0.7};
  o.ball.distanceM = (o.ball.finalXyM - o.ball.restXyM).norm();
  EXPECT_EQ(toJson(o)["target"]["reached_target"], true);
  for (const char* key : {"support_foot", "impact", "ball"}) EXPECT_TRUE(toJson(o).contains(key));
}

}  // namespace
}  // namespace naokick::physics

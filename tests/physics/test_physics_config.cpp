// physics.yaml: the foot-on-ball impact and the friction's hardness, as loaded and as written
// into the scene, and the errors a broken file gives.

#include <gtest/gtest.h>

#include <string>

#include "../unit/temp_config_dir.hpp"
#include "naokick/config/config_error.hpp"
#include "naokick/physics/physics_config.hpp"
#include "naokick/physics/sim_body.hpp"
#include "naokick/physics/sim_scene.hpp"

namespace naokick::physics {
namespace {

TEST(PhysicsConfig, TheShippedImpactIsHardAndFrictionDoesNotCreep) {
  const PhysicsConfig c = loadPhysicsConfig(std::string(NAOKICK_CONFIG_DIR) + "/physics.yaml");
  EXPECT_DOUBLE_EQ(c.footBallContactTimeConstS, 0.002);
  EXPECT_DOUBLE_EQ(c.footBallRestitution, 0.0);
  EXPECT_DOUBLE_EQ(c.footBallDampingRatio(), 1.0);  // inelastic: critically damped
  EXPECT_DOUBLE_EQ(c.footBallFriction, 0.3);
  EXPECT_DOUBLE_EQ(c.frictionImpedanceRatio, 10.0);
}

TEST(PhysicsConfig, TheSceneMeetsTheBallOnlyThroughTheFootPairs) {
  const SimScene scene = loadSimScene(NAOKICK_CONFIG_DIR);
  const std::string& xml = scene.mjcf;
  for (const char* front : {"LFront", "RFront"}) {
    const std::string pair =
        std::string(R"(<pair geom1="ball" geom2=")") + front +
        R"(" condim="3" friction="0.3 0.3 0.005 0.0001 0.0001" solref="0.002 1"/>)";
    EXPECT_NE(xml.find(pair), std::string::npos) << front;
    // No second, default-soft contact of the same pair from the collision masks.
    const std::string side(front, 1);
    EXPECT_NE(xml.find(R"(<geom name=")" + side + R"(Front" type="mesh" mesh=")" + side +
                       R"(FootFront" contype="0" conaffinity="0")"),
              std::string::npos)
        << front;
  }
  EXPECT_NE(xml.find(R"(impratio="10")"), std::string::npos);
}

// The paper's grid has ball (0.12, −0.05), 14 mm inside this foot's front: MuJoCo would fire
// it out at 2.3 m/s. fakelola refuses it, naming the part.
TEST(PhysicsScene, ABallInsideTheFootIsRefusedByName) {
  const SimScene scene = loadSimScene(NAOKICK_CONFIG_DIR);
  SimBody body(scene.mjcf, scene.physics, scene.limits, scene.robot.motors);
  try {
    body.reset(scene.stand, {0.12, -0.05});
    ADD_FAILURE() << "no error for a ball inside the right foot";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("(0.120, -0.050)"), std::string::npos) << m;
    EXPECT_NE(m.find("14.0 mm inside the robot's RFront"), std::string::npos) << m;
  }
  EXPECT_NO_THROW(body.reset(scene.stand, {0.15, -0.05})) << "Table II's ball is clear";
  EXPECT_NO_THROW(body.reset(scene.stand, {1.0, 0.0}));
}

class BrokenPhysicsConfig : public ::testing::Test {
 protected:
  void expectError(const std::string& from, const std::string& to, const std::string& key,
                   const std::string& what) {
    test::TempConfigDir dir;
    ASSERT_TRUE(dir.replace("physics.yaml", from, to));
    try {
      (void)loadPhysicsConfig(dir.file("physics.yaml"));
      ADD_FAILURE() << "no error for " << to;
    } catch (const config::ConfigError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("physics.yaml"), std::string::npos) << m;
      EXPECT_NE(m.find(key), std::string::npos) << m;
      EXPECT_NE(m.find(what), std::string::npos) << m;
    }
  }
};

TEST_F(BrokenPhysicsConfig, ImpactShorterThanTwoStepsIsRefused) {
  expectError("foot_contact_time_constant_s: 0.002", "foot_contact_time_constant_s: 0.0015",
              "ball.foot_contact_time_constant_s", "two physics steps");
}

TEST_F(BrokenPhysicsConfig, MissingFrictionRatioIsNamed) {
  expectError("friction_impedance_ratio: 10.0", "friction_ratio: 10.0",
              "ground.friction_impedance_ratio", "missing");
}

TEST_F(BrokenPhysicsConfig, RestitutionOutOfRangeIsNamed) {
  expectError("foot_restitution: 0.0", "foot_restitution: 1.0", "ball.foot_restitution", "1");
  expectError("foot_restitution: 0.0", "foot_restitution: 0.001", "ball.foot_restitution",
              "at least 0.01");
}

TEST_F(BrokenPhysicsConfig, TheOldRollingFrictionKeyIsRefused) {
  expectError("ball_rolling_deceleration_mps2: 0.30", "ball_rolling_friction_m: 0.003",
              "ground.ball_rolling_deceleration_mps2", "missing");
}

TEST_F(BrokenPhysicsConfig, NegativeFootFrictionIsNamed) {
  expectError("foot_friction: 0.3", "foot_friction: -0.3", "ball.foot_friction", "-0.3");
}

}  // namespace
}  // namespace naokick::physics

// A test robot's override folder, picked up by the ids LoLA reports: its camera's extrinsic
// (the bottom camera pitched 1° further down) moves where the camera's geometry places a pixel
// on the ground — the pinhole the DMS is measured against, and the ground truth of the DMS's
// training pairs for that robot — and its own DMS weights (a test network whose output is 1 cm
// further ahead) are the ones the robot places the ball with. A network encodes the camera pose
// it was trained under, so a robot with another camera pose needs its own weights, as the paper
// trains its network on its own robot.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "naokick/app/naokick_config.hpp"
#include "naokick/config/config_dir.hpp"
#include "naokick/vision/dms_placer.hpp"
#include "naokick/vision/projection.hpp"
#include "naokick/vision_offline/dms_dataset.hpp"
#include "temp_config_dir.hpp"

namespace naokick {
namespace {

constexpr double kOneDegree = 0.017453292519943295;
const config::RobotIds kTestRobot{"TESTBODY01", "TESTHEAD01"};

/// A copy of the config with the test robot's head folder: the bottom camera 1° further down,
/// and its own ball network: the shipped bottom_wide with its output 1 cm further ahead.
struct TestRobotConfig {
  TestRobotConfig() {
    dir.copyShippedFolder("dms");
    const double pitch = 0.6928957 + kOneDegree;
    dir.writeNew("robots/head/TESTHEAD01/nao_v6.yaml",
                 "cameras:\n  bottom:\n    pitch_down_rad: " + std::to_string(pitch) + "\n");
    std::string weights = dir.read("dms/bottom_wide.yaml");
    const std::string output = "  output:\n    mean: [0.28796795721397528,";
    const auto at = weights.find(output);
    EXPECT_NE(at, std::string::npos) << "the shipped weights changed: update this test";
    weights.replace(at, output.size(), "  output:\n    mean: [0.29796795721397528,");
    dir.writeNew("robots/head/TESTHEAD01/dms/bottom_wide.yaml", weights);
  }
  test::TempConfigDir dir;
};

Eigen::Vector3d groundOf(const vision::DmsGeometry& g, const vision::Pixel& px) {
  const vision::CameraView view = g.view(vision::Camera::Bottom, 0.0, 25.0 * kOneDegree);
  return *vision::pixelToGroundUndistorted(view, px, 0.0325);
}

TEST(RobotOverrides, TheTestRobotsCameraExtrinsicMovesTheGeometricPlacement) {
  TestRobotConfig c;
  const config::ConfigDir robot = config::configForRobot(c.dir.path(), kTestRobot);
  ASSERT_EQ(robot.overrides().size(), 1U);
  const vision::DmsGeometry mine = vision::loadDmsGeometry(robot);
  const vision::DmsGeometry defaults = vision::loadDmsGeometry(c.dir.path());
  EXPECT_NEAR(mine.model.bottomCamera.pitchDownRad,
              defaults.model.bottomCamera.pitchDownRad + kOneDegree, 1e-6);
  const vision::Pixel px{395.76, 387.16};  // the demo's ball, 0.16 m ahead
  const Eigen::Vector3d a = groundOf(defaults, px);
  const Eigen::Vector3d b = groundOf(mine, px);
  // Pitched further down, the camera sees the same pixel nearer the feet: ≈ 1 cm for 1°.
  EXPECT_LT(b.x(), a.x() - 0.005) << a.transpose() << " vs " << b.transpose();
  EXPECT_GT(b.x(), a.x() - 0.03);
  // Another robot's ids: the defaults exactly.
  const vision::DmsGeometry other =
      vision::loadDmsGeometry(config::configForRobot(c.dir.path(), {"OTHER", "OTHERHEAD"}));
  EXPECT_EQ(groundOf(other, px), a);
}

TEST(RobotOverrides, TheTestRobotsOwnNetworkPlacesTheBall) {
  TestRobotConfig c;
  const config::ConfigDir robot = config::configForRobot(c.dir.path(), kTestRobot);
  const vision::DmsPlacer mine(vision::readDmsConfig(robot.load("dms.yaml"), robot));
  const vision::DmsPlacer defaults(vision::loadDmsConfig(c.dir.file("dms.yaml")));
  const vision::Pixel px{395.76, 387.16};
  const vision::DmsPlacement a =
      defaults.place(vision::DmsObject::Ball, vision::Camera::Bottom, px, 0.0, 25.0 * kOneDegree);
  const vision::DmsPlacement b =
      mine.place(vision::DmsObject::Ball, vision::Camera::Bottom, px, 0.0, 25.0 * kOneDegree);
  ASSERT_TRUE(a.placed && b.placed);
  EXPECT_STREQ(b.network, "bottom_wide");
  EXPECT_NEAR(b.groundR.x() - a.groundR.x(), 0.01, 1e-9);
  EXPECT_NEAR(b.groundR.y(), a.groundR.y(), 1e-12);
}

TEST(RobotOverrides, NaokicksConfigTakesTheRobotsOverridesAndNamesABrokenOne) {
  TestRobotConfig c;
  const auto mine = app::loadNaokickConfig(config::configForRobot(c.dir.path(), kTestRobot));
  const auto defaults = app::loadNaokickConfig(c.dir.path());
  EXPECT_NEAR(mine->robot.model.bottomCamera.pitchDownRad,
              defaults->robot.model.bottomCamera.pitchDownRad + kOneDegree, 1e-6);
  EXPECT_EQ(mine->dms.network("bottom_wide").weights,
            c.dir.file("robots/head/TESTHEAD01/dms/bottom_wide.yaml"));
  c.dir.writeNew("robots/head/TESTHEAD01/nao_v6.yaml",
                 "cameras:\n  bottom:\n    pitch_down_rad: 2.5\n");
  try {
    (void)app::loadNaokickConfig(config::configForRobot(c.dir.path(), kTestRobot));
    ADD_FAILURE() << "a camera pitched 143° down loaded";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "robots/head/TESTHEAD01/nao_v6.yaml: cameras.bottom.pitch_down_rad: 2.5 is "
                  "outside"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace naokick

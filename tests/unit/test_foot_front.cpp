// The foot's front contour, part of the robot's body: nao_v6.yaml's `foot_front` points and the
// polynomial fitted to them at load, with the errors a broken one gives.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "naokick/config/config_error.hpp"
#include "naokick/model/robot_model.hpp"
#include "temp_config_dir.hpp"

namespace naokick::model {
namespace {

namespace fs = std::filesystem;

TEST(FootFront, TheShippedContourIsEquationEight) {
  const RobotModel m = loadRobotModel(fs::path(NAOKICK_CONFIG_DIR) / "nao_v6.yaml");
  EXPECT_EQ(m.footFront.degree, 4);
  EXPECT_EQ(m.footFront.pointsInRightSoleM.size(), 29u);
  const FootContour& contour = m.footFront.contour;
  // The points were written to 1e−10 m from (8): the fit gives (8) back.
  const auto paper8 = [](double y) {
    return -7523.85 * std::pow(y, 4) - 1504.76 * std::pow(y, 3) - 122.64 * y * y - 4.74 * y + 0.03;
  };
  for (double yR = -0.085; yR <= -0.015; yR += 0.001) {
    EXPECT_NEAR(evaluateContour(contour, Side::Right, yR + 0.05).xSoleM, paper8(yR), 1e-9);
  }
}

/// A copy of the config folder, with the foot's front broken in nao_v6.yaml.
class BrokenFootFront : public ::testing::Test {
 protected:
  void replace(const std::string& from, const std::string& to) {
    dir.replace("nao_v6.yaml", from, to);
  }
  std::string error() {
    try {
      (void)loadRobotModel(dir.file("nao_v6.yaml"));
    } catch (const config::ConfigError& e) {
      return e.what();
    }
    return "no error";
  }
  void expectError(const std::string& key, const std::string& what) {
    const std::string e = error();
    EXPECT_NE(e.find("nao_v6.yaml"), std::string::npos) << e;
    EXPECT_NE(e.find(key), std::string::npos) << e;
    EXPECT_NE(e.find(what), std::string::npos) << e;
  }
  test::TempConfigDir dir;
};

TEST_F(BrokenFootFront, FractionalDegree) {
  replace("degree: 4", "degree: 4.5");
  expectError("foot_front.degree", "whole number");
}

TEST_F(BrokenFootFront, DegreeTooHighForThePoints) {
  replace("degree: 4", "degree: 8");
  // 29 points still fix a degree-8 polynomial: this one loads.
  EXPECT_EQ(error(), "no error");
}

TEST_F(BrokenFootFront, PointWithOneNumber) {
  replace("[0.0781870626, -0.0350]", "[0.0781870626]");
  expectError("foot_front.points_in_right_sole_m", "point 0 is not a pair");
}

TEST_F(BrokenFootFront, PointNotANumber) {
  replace("[0.0781870626, -0.0350]", "[tip, -0.0350]");
  expectError("foot_front.points_in_right_sole_m", "point 0 element 0 is not a number");
}

TEST_F(BrokenFootFront, PointInMillimetres) {
  replace("[0.0781870626, -0.0350]", "[78.1870626, -35.0]");
  expectError("foot_front.points_in_right_sole_m", "not in metres");
}

TEST_F(BrokenFootFront, PointsNotAList) {
  replace("  points_in_right_sole_m:\n", "  points_in_right_sole_m: 3\n  old_points:\n");
  expectError("foot_front.points_in_right_sole_m", "not a list");
}

}  // namespace
}  // namespace naokick::model

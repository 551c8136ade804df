#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "naokick/config/config_error.hpp"
#include "naokick/kick/kick_config.hpp"
#include "temp_config_dir.hpp"

namespace naokick::kick {
namespace {

namespace fs = std::filesystem;

TEST(KickConfig, TheShippedFileLoadsAndItsContourIsEquationEight) {
  const KickConfig c = loadKickConfig(fs::path(NAOKICK_CONFIG_DIR) / "kick.yaml");
  EXPECT_DOUBLE_EQ(c.ballRadiusM, 0.0325);
  EXPECT_EQ(c.contourDegree, 4);
  EXPECT_EQ(c.contourPointsInRightSoleM.size(), 29u);
  EXPECT_DOUBLE_EQ(c.contactHeightAboveSoleM, 0.0225);
  EXPECT_DOUBLE_EQ(c.startOffsetAlongKUpM.x(), -0.05);
  EXPECT_DOUBLE_EQ(c.endOffsetAlongKUpM.x(), 0.04);
  EXPECT_DOUBLE_EQ(c.toContactS, 0.15);
  EXPECT_DOUBLE_EQ(c.afterContactS, 0.15);
  EXPECT_DOUBLE_EQ(c.goalTargetInsetFraction, 0.25);
  EXPECT_DOUBLE_EQ(c.comMarginM, 0.020);
  EXPECT_DOUBLE_EQ(c.footClearanceM, 0.010);
  EXPECT_GT(c.inclineS, 0.0);
  EXPECT_GT(c.tractionS, 0.0);
  EXPECT_GT(c.wrapUpS, 0.0);
  // The points were written to 1e−10 m from (8): the fit gives (8) back.
  const auto paper8 = [](double y) {
    return -7523.85 * std::pow(y, 4) - 1504.76 * std::pow(y, 3) - 122.64 * y * y - 4.74 * y + 0.03;
  };
  for (double yR = -0.085; yR <= -0.015; yR += 0.001) {
    EXPECT_NEAR(evaluateContour(c.contour, Side::Right, yR + 0.05).xSoleM, paper8(yR), 1e-9);
  }
}

/// A copy of the config folder, with one thing broken in kick.yaml.
class BrokenKickConfig : public ::testing::Test {
 protected:
  void replace(const std::string& from, const std::string& to) {
    dir.replace("kick.yaml", from, to);
  }
  std::string error() {
    try {
      (void)loadKickConfig(dir.file("kick.yaml"));
    } catch (const config::ConfigError& e) {
      return e.what();
    }
    return "no error";
  }
  void expectError(const std::string& key, const std::string& what) {
    const std::string e = error();
    EXPECT_NE(e.find("kick.yaml"), std::string::npos) << e;
    EXPECT_NE(e.find(key), std::string::npos) << e;
    EXPECT_NE(e.find(what), std::string::npos) << e;
  }
  test::TempConfigDir dir;
};

TEST_F(BrokenKickConfig, MissingBallRadius) {
  replace("radius_m: 0.0325", "diameter_m: 0.065");
  expectError("ball.radius_m", "missing");
}

TEST_F(BrokenKickConfig, BallRadiusInMillimetres) {
  replace("radius_m: 0.0325", "radius_m: 32.5");
  expectError("ball.radius_m", "outside");
}

TEST_F(BrokenKickConfig, FractionalDegree) {
  replace("degree: 4", "degree: 4.5");
  expectError("foot_contour.degree", "whole number");
}

TEST_F(BrokenKickConfig, DegreeTooHighForThePoints) {
  replace("degree: 4", "degree: 8");
  // 29 points still fix a degree-8 polynomial: this one loads.
  EXPECT_EQ(error(), "no error");
}

TEST_F(BrokenKickConfig, PointWithOneNumber) {
  replace("[0.0781870626, -0.0350]", "[0.0781870626]");
  expectError("foot_contour.points_in_right_sole_m", "point 0 is not a pair");
}

TEST_F(BrokenKickConfig, PointNotANumber) {
  replace("[0.0781870626, -0.0350]", "[tip, -0.0350]");
  expectError("foot_contour.points_in_right_sole_m", "point 0 element 0 is not a number");
}

TEST_F(BrokenKickConfig, PointInMillimetres) {
  replace("[0.0781870626, -0.0350]", "[78.1870626, -35.0]");
  expectError("foot_contour.points_in_right_sole_m", "not in metres");
}

TEST_F(BrokenKickConfig, PointsNotAList) {
  replace("  points_in_right_sole_m:\n", "  points_in_right_sole_m: 3\n  old_points:\n");
  expectError("foot_contour.points_in_right_sole_m", "not a list");
}

TEST_F(BrokenKickConfig, MissingContactHeight) {
  replace("contact_height_above_sole_m: 0.0225", "contact_height_m: 0.0225");
  expectError("foot_contour.contact_height_above_sole_m", "missing");
}

TEST_F(BrokenKickConfig, RetractionInFrontOfTheBall) {
  replace("start_offset_along_k_up_m: [-0.05, 0.02]", "start_offset_along_k_up_m: [0.05, 0.02]");
  expectError("kick_path.start_offset_along_k_up_m", "behind the ball");
}

TEST_F(BrokenKickConfig, OffsetWithThreeNumbers) {
  replace("end_offset_along_k_up_m: [0.04, 0.01]", "end_offset_along_k_up_m: [0.04, 0.0, 0.01]");
  expectError("kick_path.end_offset_along_k_up_m", "[along_k_m, up_m]");
}

TEST_F(BrokenKickConfig, TimeNotANumber) {
  replace("to_contact_s: 0.15", "to_contact_s: fast");
  expectError("kick_path.to_contact_s", "not a number");
}

TEST_F(BrokenKickConfig, InsetPastTheMiddle) {
  replace("target_inset_fraction: 0.25", "target_inset_fraction: 0.75");
  expectError("goal.target_inset_fraction", "outside");
}

TEST_F(BrokenKickConfig, MissingComMargin) {
  replace("com_margin_m: 0.020", "com_margin: 0.020");
  expectError("margins.com_margin_m", "missing");
}

TEST_F(BrokenKickConfig, MissingPhasesSection) {
  replace("phases:", "phase:");
  expectError("phases", "missing");
}

TEST(KickConfigFile, MissingFileIsNamed) {
  try {
    (void)loadKickConfig("/nonexistent/kick.yaml");
    FAIL() << "no error";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/kick.yaml"), std::string::npos);
  }
}

}  // namespace
}  // namespace naokick::kick

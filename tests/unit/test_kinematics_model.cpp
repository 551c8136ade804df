// Loading config/nao_v6.yaml: the shipped file loads, and a missing or malformed field is a
// ConfigError that names the field.

#include <gtest/gtest.h>

#include <string>

#include "naokick/config/config_error.hpp"
#include "temp_config_dir.hpp"
#include "test_kinematics_common.hpp"

namespace naokick::model {
namespace {

TEST(RobotModel, TheShippedModelLoads) {
  const RobotModel& m = test::model();
  EXPECT_DOUBLE_EQ(m.hipOffsetYM, 0.050);
  EXPECT_DOUBLE_EQ(m.tibiaLengthM, 0.1029);
  EXPECT_DOUBLE_EQ(m.footHeightM, 0.04519);
  EXPECT_DOUBLE_EQ(m.leg[0][2].massKg, 0.38968);
  EXPECT_DOUBLE_EQ(m.leg[1][2].comM.y(), -m.leg[0][2].comM.y());  // right mirrored
  EXPECT_NEAR(m.hipYawPitchAxisOf(Side::Right).norm(), 1.0, 1e-15);
  EXPECT_DOUBLE_EQ(m.sole.frontM, 0.114);
  EXPECT_DOUBLE_EQ(m.stand.hipHeightM, 0.220);
}

/// A copy of the config folder in which nao_v6.yaml is broken, one thing at a time.
class BrokenModel : public ::testing::Test {
 protected:
  /// The error of loading the shipped nao_v6.yaml with its first `from` replaced by `to`.
  std::string errorAfter(const std::string& from, const std::string& to) {
    dir.restore("nao_v6.yaml");  // each call breaks the shipped file, not the last broken one
    if (!dir.replace("nao_v6.yaml", from, to)) return "";
    try {
      (void)loadRobotModel(dir.file("nao_v6.yaml"));
    } catch (const config::ConfigError& e) {
      return e.what();
    }
    return "no error";
  }
  naokick::test::TempConfigDir dir;  // not model::test
};

TEST_F(BrokenModel, MissingFieldIsNamed) {
  const std::string e = errorAfter("  thigh_length_m: 0.100", "  thigh_m: 0.100");
  EXPECT_NE(e.find("links.thigh_length_m: missing"), std::string::npos) << e;
}

TEST_F(BrokenModel, NotANumberIsNamed) {
  const std::string e = errorAfter("hip_height_m: 0.220", "hip_height_m: tall");
  EXPECT_NE(e.find("stand.hip_height_m"), std::string::npos) << e;
  EXPECT_NE(e.find("not a number"), std::string::npos) << e;
}

TEST_F(BrokenModel, MillimetresInsteadOfMetresAreCaught) {
  const std::string e = errorAfter("tibia_length_m: 0.1029", "tibia_length_m: 102.9");
  EXPECT_NE(e.find("links.tibia_length_m"), std::string::npos) << e;
  const std::string c =
      errorAfter("com_m: [0.00138, 0.00221, -0.05373]", "com_m: [1.38, 2.21, -53.73]");
  EXPECT_NE(c.find("masses.thigh.com_m"), std::string::npos) << c;
}

TEST_F(BrokenModel, MalformedVectorIsNamed) {
  const std::string e =
      errorAfter("com_m: [0.00453, 0.00225, -0.04936]", "com_m: [0.00453, 0.00225]");
  EXPECT_NE(e.find("masses.tibia.com_m: is not a list of 3 numbers"), std::string::npos) << e;
}

TEST_F(BrokenModel, AnAxisTheIkIsNotWrittenForIsRefused) {
  const std::string e =
      errorAfter("LHipYawPitch: [0.0, 0.7071, -0.7071]", "LHipYawPitch: [0.0, 0.7071, 0.7071]");
  EXPECT_NE(e.find("axes.LHipYawPitch"), std::string::npos) << e;
}

TEST_F(BrokenModel, MissingFileIsNamed) {
  try {
    (void)loadRobotModel("/nonexistent/nao_v6.yaml");
    FAIL();
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/nao_v6.yaml"), std::string::npos);
  }
}

}  // namespace
}  // namespace naokick::model

// Per-robot config: override folders chosen by the ids LoLA reports, layered over the defaults
// key by key; a missing folder is fine, a broken one is named with its file and key.

#include <gtest/gtest.h>

#include <string>

#include "naokick/config/config_dir.hpp"
#include "naokick/config/config_error.hpp"
#include "temp_config_dir.hpp"

namespace naokick::config {
namespace {

const RobotIds kTestRobot{"TESTBODY01", "TESTHEAD01"};

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ConfigLayers, WithoutAnOverrideFolderTheDefaultsAreInEffect) {
  test::TempConfigDir dir;
  const ConfigDir c = configForRobot(dir.path(), kTestRobot);
  EXPECT_TRUE(c.overrides().empty());
  EXPECT_DOUBLE_EQ(c.load("kick.yaml").child("ball").number("radius_m"), 0.0325);
  EXPECT_EQ(c.resolve("dms/bottom.yaml"), dir.file("dms/bottom.yaml"));
}

TEST(ConfigLayers, AHeadOverrideIsPickedUpByIdKeyByKeyAndOverTheBodys) {
  test::TempConfigDir dir;
  dir.writeNew("robots/body/TESTBODY01/kick.yaml", "ball:\n  radius_m: 0.040\n");
  dir.writeNew("robots/head/TESTHEAD01/kick.yaml", "ball:\n  radius_m: 0.050\n");
  dir.writeNew("robots/head/OTHERHEAD/kick.yaml", "ball:\n  radius_m: 0.060\n");
  const ConfigDir c = configForRobot(dir.path(), kTestRobot);
  ASSERT_EQ(c.overrides().size(), 2U);
  const YamlNode kick = c.load("kick.yaml");
  EXPECT_DOUBLE_EQ(kick.child("ball").number("radius_m"), 0.050) << "the head's, over the body's";
  // Only the key set is changed: the rest of the file is the defaults'.
  EXPECT_DOUBLE_EQ(kick.child("contact").number("height_above_sole_m"), 0.0225);
  const ConfigDir bodyOnly = configForRobot(dir.path(), {"TESTBODY01", "NOHEAD"});
  EXPECT_DOUBLE_EQ(bodyOnly.load("kick.yaml").child("ball").number("radius_m"), 0.040);
}

TEST(ConfigLayers, AnOverriddenValueOutOfRangeNamesTheOverrideFile) {
  test::TempConfigDir dir;
  dir.writeNew("robots/head/TESTHEAD01/kick.yaml", "ball:\n  radius_m: 32.5\n");
  const ConfigDir c = configForRobot(dir.path(), kTestRobot);
  const std::string e =
      errorOf([&] { (void)c.load("kick.yaml").child("ball").number("radius_m", 0.01, 0.2); });
  EXPECT_NE(e.find("robots/head/TESTHEAD01/kick.yaml: ball.radius_m: 32.5 is outside"),
            std::string::npos)
      << e;
}

TEST(ConfigLayers, ABrokenOverrideIsNamedWithItsFileAndKey) {
  test::TempConfigDir dir;
  dir.writeNew("robots/head/TESTHEAD01/kick.yaml", "ball:\n  radius_mm: 32.5\n");
  std::string e = errorOf([&] { (void)configForRobot(dir.path(), kTestRobot); });
  EXPECT_NE(e.find("robots/head/TESTHEAD01/kick.yaml: ball.radius_mm: overrides nothing"),
            std::string::npos)
      << e;
  dir.writeNew("robots/head/TESTHEAD01/kick.yaml", "ball: 0.04\n");
  e = errorOf([&] { (void)configForRobot(dir.path(), kTestRobot); });
  EXPECT_NE(e.find("kick.yaml: ball: is a value where"), std::string::npos) << e;
  dir.writeNew("robots/head/TESTHEAD01/kick.yaml", "ball: [radius_m: 0.04\n");
  e = errorOf([&] { (void)configForRobot(dir.path(), kTestRobot); });
  EXPECT_NE(e.find("robots/head/TESTHEAD01/kick.yaml: not valid YAML"), std::string::npos) << e;
  std::filesystem::remove(dir.file("robots/head/TESTHEAD01/kick.yaml"));
  dir.writeNew("robots/head/TESTHEAD01/kicks.yaml", "ball:\n  radius_m: 0.04\n");
  e = errorOf([&] { (void)configForRobot(dir.path(), kTestRobot); });
  EXPECT_NE(e.find("robots/head/TESTHEAD01/kicks.yaml: overrides nothing: the defaults have no"),
            std::string::npos)
      << e;
}

TEST(ConfigLayers, AnIdThatIsNotAPlainNameIsRefused) {
  test::TempConfigDir dir;
  const std::string e = errorOf([&] { (void)configForRobot(dir.path(), {"../../etc", ""}); });
  EXPECT_NE(e.find("body id '../../etc' is not a plain name"), std::string::npos) << e;
  EXPECT_EQ(errorOf([&] { (void)configForRobot(dir.path(), {"", ""}); }), "no error");
}

TEST(ConfigLayers, AWholeFileSuchAsANetworksWeightsIsTheRobotsOwnWhereItHasOne) {
  test::TempConfigDir dir;
  dir.copyShippedFolder("dms");
  dir.writeNew("robots/head/TESTHEAD01/dms/bottom.yaml", dir.read("dms/bottom.yaml"));
  const ConfigDir c = configForRobot(dir.path(), kTestRobot);
  EXPECT_EQ(c.resolve("dms/bottom.yaml"), dir.file("robots/head/TESTHEAD01/dms/bottom.yaml"));
  EXPECT_EQ(c.resolve("dms/top.yaml"), dir.file("dms/top.yaml"));
}

}  // namespace
}  // namespace naokick::config

// The paper's Fig. 6 flow end to end (`naokick --auto`): rendered bottom and top camera frames
// (synthetic) as the camera source, the ball and the goal posts detected and placed by the DMS
// in the vision thread, the kick planned from them and played against fakelola --echo; and a
// ball out of reach, which is refused with the offset to walk instead.

#include <gtest/gtest.h>

#include <numbers>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "loop_run.hpp"
#include "naokick/vision_offline/dms_dataset.hpp"
#include "naokick/vision_offline/scene_renderer.hpp"

namespace naokick::test {
namespace {

using namespace std::chrono_literals;
constexpr double kDeg = std::numbers::pi / 180.0;

/// Renders one camera's frame at the DMS head pose (0°, 25°) and writes it as PNG.
vision::GroundTruth renderTo(const fs::path& png, vision::Camera camera,
                             std::optional<Eigen::Vector2d> ball) {
  const vision::DmsGeometry g = vision::loadDmsGeometry(NAOKICK_CONFIG_DIR);
  const vision::SceneRenderer renderer(g.view(camera, 0.0, 25 * kDeg));
  // The robot 2 m in front of the opponent goal, facing it.
  const vision::RenderedFrame f = renderer.render(vision::splScene(2.0, 0.0, 0.0, ball));
  cv::Mat bgr;
  cv::cvtColor(f.yuyv, bgr, cv::COLOR_YUV2BGR_YUYV);
  EXPECT_TRUE(cv::imwrite(png.string(), bgr));
  return f.truth;
}

struct AutoRun {
  int exit = -1;
  nlohmann::json nao;
  nlohmann::json fake;
  std::string log;
};

AutoRun runAuto(const std::string& name, const Eigen::Vector2d& ball,
                vision::GroundTruth& bottomTruth, vision::GroundTruth& topTruth) {
  const fs::path dir = scratchDir(name);
  bottomTruth = renderTo(dir / "bottom.png", vision::Camera::Bottom, ball);
  topTruth = renderTo(dir / "top.png", vision::Camera::Top, std::nullopt);
  const fs::path sock = dir / "lola.sock";
  ChildProcess fake({NAOKICK_FAKELOLA, "--echo", "--socket", sock.string(), "--press-chest-at",
                     "50", "--exit-on-disconnect", "--frames", "6000", "--report",
                     (dir / "fake.json").string(), "--config", NAOKICK_CONFIG_DIR},
                    (dir / "fake.txt").string());
  AutoRun r;
  if (!waitForSocket(sock, 5s)) return r;
  ChildProcess nao(
      {NAOKICK_BINARY, "--lola", sock.string(), "--auto", "--images", (dir / "bottom.png").string(),
       "--top-images", (dir / "top.png").string(), "--once", "--report",
       (dir / "nao.json").string(), "--config", NAOKICK_CONFIG_DIR},
      (dir / "nao.txt").string());
  const auto exit = nao.waitFor(90s);
  r.log = readText(dir / "nao.txt");
  if (!exit) return r;
  r.exit = *exit;
  fake.waitFor(10s);
  r.nao = readJsonFile(dir / "nao.json");
  r.fake = readJsonFile(dir / "fake.json");
  return r;
}

TEST(Auto, BallAndGoalFromTheCamerasArePlacedPlannedAndKicked) {
  vision::GroundTruth bottom, top;
  const AutoRun r = runAuto("auto_kick", {0.16, -0.05}, bottom, top);
  ASSERT_EQ(r.exit, 0) << r.log;
  std::cout << "auto: " << r.nao["auto"].dump() << "\n";
  const auto& a = r.nao["auto"];
  EXPECT_EQ(a["outcome"], "planned") << r.log;
  EXPECT_EQ(r.nao["kicks_played"].get<int>(), 1);
  EXPECT_GT(a["frames"].get<int>(), 10) << "the vision thread kept grabbing";
  // The ball the plan used: where the renderer put it, to a few millimetres (detector + DMS).
  const auto& ball = a["percept"]["ball"]["ground_R"];
  EXPECT_NEAR(ball[0].get<double>(), bottom.ballCentreR.x(), 0.004);
  EXPECT_NEAR(ball[1].get<double>(), bottom.ballCentreR.y(), 0.004);
  EXPECT_NEAR(a["percept"]["head_rad"][1].get<double>(), 25 * kDeg, 0.5 * kDeg)
      << "the head stood at the DMS pose";
  // The posts 2.5 m away: within 15 cm (the top network's error grows with distance).
  ASSERT_TRUE(top.hasGoal);
  const auto& left = a["percept"]["left_post"]["ground_R"];
  const auto& right = a["percept"]["right_post"]["ground_R"];
  EXPECT_NEAR(left[0].get<double>(), top.postBaseR[0].x(), 0.15);
  EXPECT_NEAR(left[1].get<double>(), top.postBaseR[0].y(), 0.05);
  EXPECT_NEAR(right[0].get<double>(), top.postBaseR[1].x(), 0.15);
  EXPECT_NEAR(right[1].get<double>(), top.postBaseR[1].y(), 0.05);
  // The paper's rule: ball on the right (y < 0) → right leg, toward the goal's left side.
  EXPECT_EQ(a["plan"]["leg"], "right");
  EXPECT_GT(a["plan"]["target"][1].get<double>(), 0.0);
  expectNoInvalidReplies(r.fake);
  EXPECT_EQ(r.nao["safety"]["clamped"].get<int>(), 0);
  EXPECT_EQ(r.nao["final_max_stiffness"].get<double>(), 0.0);
}

TEST(Auto, BallOutOfReachIsRefusedWithTheOffsetToWalk) {
  vision::GroundTruth bottom, top;
  const AutoRun r = runAuto("auto_far", {0.42, 0.15}, bottom, top);
  ASSERT_EQ(r.exit, 0) << r.log;
  const auto& a = r.nao["auto"];
  EXPECT_EQ(a["outcome"], "refused") << r.log;
  EXPECT_EQ(r.nao["kicks_played"].get<int>(), 0);
  EXPECT_FALSE(a["plan"]["accepted"].get<bool>());
  ASSERT_TRUE(a["plan"].contains("suggested_offset_m")) << a.dump();
  EXPECT_GT(a["plan"]["suggested_offset_m"][0].get<double>(), 0.1) << "walk forward";
  EXPECT_NE(r.log.find("walk by"), std::string::npos) << r.log;
  EXPECT_EQ(r.nao["final_max_stiffness"].get<double>(), 0.0) << "sat down and released";
}

}  // namespace
}  // namespace naokick::test

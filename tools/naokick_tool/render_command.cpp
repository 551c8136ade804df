#include "render_command.hpp"

#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "naokick/config/config_dir.hpp"
#include "naokick/model/joint_limits.hpp"
#include "naokick/tool/cli_checks.hpp"
#include "naokick/tool/number_list.hpp"
#include "naokick/vision/image_io.hpp"
#include "naokick/vision_offline/dms_dataset.hpp"
#include "naokick/vision_offline/scene_renderer.hpp"

namespace naokick::tool {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct RenderOptions {
  std::string configDir = config::defaultConfigDir().string();
  std::string camera = "bottom";
  std::string ball;
  std::string field = "2.5,0,0";
  std::string head = "0,25";
  std::string out;
  std::uint64_t seed = 1;
  double noise = 2.0;
  bool json = false;
};

nlohmann::json pixel(const std::optional<vision::Pixel>& p) {
  if (!p) return nullptr;
  return {p->u, p->v};
}

int runRender(const RenderOptions& o) {
  if (o.camera != "top" && o.camera != "bottom") throw UsageError("--camera: top or bottom");
  const vision::Camera camera = o.camera == "top" ? vision::Camera::Top : vision::Camera::Bottom;
  const auto field = parseNumberList(o.field, 3, "--field (robot x,y in m and heading in degrees)");
  const auto head = parseNumberList(o.head, 2, "--head (yaw,pitch in degrees)");
  std::optional<Eigen::Vector2d> ball;
  if (!o.ball.empty()) {
    const auto b = parseNumberList(o.ball, 2, "--ball (x,y in m, {R})");
    ball = Eigen::Vector2d(b[0], b[1]);
  }
  const vision::DmsGeometry geometry = vision::loadDmsGeometry(o.configDir);
  const vision::SceneRenderer renderer(geometry.view(camera, head[0] * kDeg, head[1] * kDeg));
  const vision::Scene scene = vision::splScene(field[0], field[1], field[2] * kDeg, ball);
  vision::RenderOptions ro;
  ro.noiseSigma = o.noise;
  ro.seed = o.seed;
  const vision::RenderedFrame frame = renderer.render(scene, ro);
  cv::Mat bgr;
  cv::cvtColor(frame.yuyv, bgr, cv::COLOR_YUV2BGR_YUYV);
  if (const std::string error = vision::writeImage(o.out, bgr); !error.empty()) {
    throw UsageError(fmt::format("cannot write --out '{}': {}", o.out, error));
  }

  const vision::GroundTruth& t = frame.truth;
  nlohmann::json j = {{"camera", o.camera},
                      {"image", o.out},
                      {"synthetic", true},
                      {"head_deg", {head[0], head[1]}},
                      {"field_pose", {field[0], field[1], field[2]}}};
  if (ball) {
    j["ball"] = {{"centre_R", {t.ballCentreR.x(), t.ballCentreR.y(), t.ballCentreR.z()}},
                 {"pixel", pixel(t.ballCentrePx)},
                 {"fully_visible", t.ballFullyVisible}};
  }
  if (t.hasGoal) {
    j["goal"] = {{"left_post_R", {t.postBaseR[0].x(), t.postBaseR[0].y()}},
                 {"right_post_R", {t.postBaseR[1].x(), t.postBaseR[1].y()}},
                 {"left_post_pixel", pixel(t.postBasePx[0])},
                 {"right_post_pixel", pixel(t.postBasePx[1])}};
  }
  if (o.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << fmt::format("{} camera frame (synthetic, noise σ {}) → {}\n", o.camera, o.noise,
                             o.out);
    if (ball) {
      std::cout << fmt::format(
          "  ball centre in {{R}}: ({:.4f}, {:.4f}) m, pixel {}{}\n", t.ballCentreR.x(),
          t.ballCentreR.y(),
          t.ballCentrePx ? fmt::format("({:.2f}, {:.2f})", t.ballCentrePx->u, t.ballCentrePx->v)
                         : "none",
          t.ballFullyVisible ? "" : " (not fully visible)");
    }
    if (t.hasGoal) {
      std::cout << fmt::format("  goal posts in {{R}}: ({:.3f}, {:.3f}) and ({:.3f}, {:.3f}) m\n",
                               t.postBaseR[0].x(), t.postBaseR[0].y(), t.postBaseR[1].x(),
                               t.postBaseR[1].y());
    }
  }
  return 0;
}

}  // namespace

void addRenderCommand(CLI::App& app, std::function<int()>& run) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* r = app.add_subcommand(
      "render", "a synthetic 640×480 camera frame of an SPL field with its ground truth (PNG)");
  r->add_option("--config", o->configDir, "config directory");
  r->add_option("--camera", o->camera, "top | bottom")->default_val("bottom");
  r->add_option("--ball", o->ball, "ball ground point x,y in {R} (m); none if not given");
  r->add_option("--field", o->field, "robot on the field: x,y (m), heading (deg); 0,0 = centre")
      ->default_val("2.5,0,0");
  r->add_option("--head", o->head, "head yaw,pitch in degrees")->default_val("0,25");
  r->add_option("--noise", o->noise, "sensor noise σ (digital levels)")
      ->check(finiteIn(0.0, 255.0))
      ->default_val(2.0);
  r->add_option("--seed", o->seed, "noise seed")->check(wholeNonNegative())->default_val(1);
  r->add_option("--out", o->out, "PNG file")->required();
  r->add_flag("--json", o->json, "ground truth as JSON");
  r->callback([&run, o] { run = [o] { return runRender(*o); }; });
}

}  // namespace naokick::tool

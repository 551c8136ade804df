// Compute time of the DMS (synthetic frames): one network inference for each shipped network,
// one DmsPlacer::place (network selection + inference, what the vision thread pays per object),
// the ball detector on one rendered 640×480 YUYV frame, detector + DMS together, and the goal
// post detector on a top camera frame.

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <numbers>

#include "naokick/dms/mlp_io.hpp"
#include "naokick/vision/dms_placer.hpp"
#include "naokick/vision/perception.hpp"
#include "naokick/vision_offline/dms_dataset.hpp"
#include "naokick/vision_offline/scene_renderer.hpp"

namespace {

using namespace naokick;
namespace nv = naokick::vision;
constexpr double kDeg = std::numbers::pi / 180.0;
const std::filesystem::path kConfig = NAOKICK_CONFIG_DIR;

const nv::DmsConfig& dmsConfig() {
  static const nv::DmsConfig c = nv::loadDmsConfig(kConfig / "dms.yaml");
  return c;
}
const nv::DmsGeometry& geometry() {
  static const nv::DmsGeometry g = nv::loadDmsGeometry(kConfig);
  return g;
}
const nv::DmsPlacer& placer() {
  static const nv::DmsPlacer p(dmsConfig());
  return p;
}
const cv::Mat& frame(nv::Camera camera) {
  static const cv::Mat bottom =
      nv::SceneRenderer(geometry().view(nv::Camera::Bottom, 0, 25 * kDeg))
          .render(nv::splScene(2.0, 0.0, 0.0, Eigen::Vector2d(0.16, -0.05)))
          .yuyv;
  static const cv::Mat top = nv::SceneRenderer(geometry().view(nv::Camera::Top, 0, 25 * kDeg))
                                 .render(nv::splScene(2.0, 0.0, 0.0, std::nullopt))
                                 .yuyv;
  return camera == nv::Camera::Top ? top : bottom;
}

void BM_NetworkInference(benchmark::State& state, const char* name) {
  const nv::DmsNetworkConfig& c = dmsConfig().network(name);
  const dms::Mlp net = dms::loadMlp(c.weights);
  Eigen::Vector4d in(80.0, 20.0, 0.0, 25 * kDeg);
  for (auto _ : state) {
    const Eigen::Vector2d g = c.task.headPoseInput ? net.infer(in) : net.infer(in.head<2>());
    benchmark::DoNotOptimize(g);
    in(0) += 1e-9;  // a new input each time
  }
  state.SetLabel(fmt::format("{} parameters", net.parameterCount()));
}
BENCHMARK_CAPTURE(BM_NetworkInference, bottom_paper_2_4_8_4_2, "bottom");
BENCHMARK_CAPTURE(BM_NetworkInference, bottom_wide_2_16_16_16_2, "bottom_wide");
BENCHMARK_CAPTURE(BM_NetworkInference, bottom_head_4_16_16_16_2, "bottom_head");

void BM_PlaceBall(benchmark::State& state) {
  nv::Pixel px{300.0, 400.0};
  for (auto _ : state) {
    const nv::DmsPlacement p =
        placer().place(nv::DmsObject::Ball, nv::Camera::Bottom, px, 0.0, 25 * kDeg);
    benchmark::DoNotOptimize(p);
    px.u += 1e-9;
  }
}
BENCHMARK(BM_PlaceBall);

void BM_BallDetector(benchmark::State& state) {
  const nv::CameraConfig& cams = geometry().cameras;
  const nv::BallDetector detector(cams.ballDetector, cams.bottom);
  frame(nv::Camera::Bottom);  // rendered once, outside the timing
  for (auto _ : state) benchmark::DoNotOptimize(detector.detect(frame(nv::Camera::Bottom)));
}
BENCHMARK(BM_BallDetector)->Unit(benchmark::kMillisecond);

void BM_DetectorPlusDms(benchmark::State& state) {
  const nv::Perception perception(geometry().cameras, placer());
  frame(nv::Camera::Bottom);
  for (auto _ : state) {
    const nv::PlacedPoint b = perception.ball(frame(nv::Camera::Bottom), 0.0, 25 * kDeg);
    if (!b.placed) state.SkipWithError("ball not placed");
    benchmark::DoNotOptimize(b);
  }
}
BENCHMARK(BM_DetectorPlusDms)->Unit(benchmark::kMillisecond);

void BM_GoalPostsPlusDms(benchmark::State& state) {
  const nv::Perception perception(geometry().cameras, placer());
  nv::PlacedPoint l, r;
  frame(nv::Camera::Top);
  for (auto _ : state) {
    perception.goalPosts(frame(nv::Camera::Top), 0.0, 25 * kDeg, l, r);
    if (!r.placed) state.SkipWithError("posts not placed");
    benchmark::DoNotOptimize(l);
  }
}
BENCHMARK(BM_GoalPostsPlusDms)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

#include "dms_commands.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>

#include "dms_plots.hpp"
#include "naokick/config/config_dir.hpp"
#include "naokick/dms/mlp_io.hpp"
#include "naokick/model/joint_limits.hpp"
#include "naokick/tool/cli_checks.hpp"
#include "naokick/tool/number_list.hpp"
#include "naokick/vision/dms_config.hpp"
#include "naokick/vision/dms_placer.hpp"
#include "naokick/vision_offline/checkerboard_calibration.hpp"
#include "naokick/vision_offline/dms_evaluation.hpp"
#include "naokick/vision_offline/scene_renderer.hpp"

namespace naokick::tool {
namespace {

namespace fs = std::filesystem;
namespace nv = naokick::vision;
constexpr double kDeg = std::numbers::pi / 180.0;

struct DmsOptions {
  std::string configDir = config::defaultConfigDir().string();
  std::string robot;  // "BODY,HEAD": that robot's override folders over the defaults
  std::string network;
  std::string data;
  std::string out;
  std::string weights;
  // dms
  std::string camera = "bottom";
  std::string object = "ball";
  std::string pixel;
  std::string head = "0,25";
  bool json = false;
  // dms-train
  std::string optimizer;
  int iterations = -1;
  double learningRate = -1.0;
  std::string lossCsv;
  std::string lossPng;
  bool quiet = false;
  // dms-eval
  std::string scatter;
  std::string errorsCsv;
  int calibrationImages = 20;
};

/// The defaults, or with --robot that robot's override folders over them: its own camera
/// mounts for the geometry and the datasets, its own weights for the networks.
config::ConfigDir configOf(const DmsOptions& o) {
  if (o.robot.empty()) return config::ConfigDir(o.configDir);
  const auto comma = o.robot.find(',');
  if (comma == std::string::npos) throw UsageError("--robot: '" + o.robot + "' is not BODY,HEAD");
  return config::configForRobot(o.configDir, {o.robot.substr(0, comma), o.robot.substr(comma + 1)});
}

nv::DmsConfig dmsConfig(const DmsOptions& o) {
  const config::ConfigDir dir = configOf(o);
  return nv::readDmsConfig(dir.load("dms.yaml"), dir);
}

std::vector<nv::DmsSample> readSet(const fs::path& dir, const char* name) {
  try {
    return nv::readDmsCsv(dir / fmt::format("{}.csv", name));
  } catch (const std::runtime_error& e) {
    throw UsageError(fmt::format("--data: {} (make it with naokick-tool dms-dataset)", e.what()));
  }
}

// ---- dms ---------------------------------------------------------------------------------

/// --pixel inside the 640×480 image.
std::vector<double> pixelOf(const DmsOptions& o) {
  const auto px = parseNumberList(o.pixel, 2, "--pixel (u,v: column,row on the 640×480 image)");
  if (px[0] < 0.0 || px[0] >= 640.0 || px[1] < 0.0 || px[1] >= 480.0) {
    throw UsageError(fmt::format(
        "--pixel: ({}, {}) is outside the 640×480 image (0 ≤ u < 640, 0 ≤ v < 480)", px[0], px[1]));
  }
  return px;
}

/// --head within the head joints' limits (joints.yaml).
std::vector<double> headOf(const DmsOptions& o) {
  const auto head = parseNumberList(o.head, 2, "--head (yaw,pitch in degrees)");
  const model::JointLimits limits = model::readJointLimits(configOf(o).load("joints.yaml"));
  for (const auto& [i, joint] : {std::pair{std::size_t{0}, lola::Joint::HeadYaw},
                                 std::pair{std::size_t{1}, lola::Joint::HeadPitch}}) {
    const model::JointLimit& l = limits[joint];
    if (!l.contains(head[i] * kDeg)) {
      throw UsageError(fmt::format("--head: {} = {}° is beyond its limits [{:.1f}°, {:.1f}°]",
                                   lola::name(joint), head[i], l.minRad / kDeg, l.maxRad / kDeg));
    }
  }
  return head;
}

int runDms(const DmsOptions& o) {
  const nv::DmsConfig cfg = dmsConfig(o);
  const nv::DmsPlacer placer(cfg);
  const auto px = pixelOf(o);
  const auto head = headOf(o);
  if (o.camera != "top" && o.camera != "bottom") throw UsageError("--camera: top or bottom");
  if (o.object != "ball" && o.object != "target") throw UsageError("--object: ball or target");
  const nv::Camera camera = o.camera == "top" ? nv::Camera::Top : nv::Camera::Bottom;
  const nv::DmsObject object = o.object == "ball" ? nv::DmsObject::Ball : nv::DmsObject::Target;
  const nv::Pixel pixel{px[0], px[1]};
  const nv::ImagePoint image = nv::pixelToImageFrame(pixel);
  const nv::DmsPlacement p = placer.place(object, camera, pixel, head[0] * kDeg, head[1] * kDeg);

  // The pinhole through the kinematic chain beside it, at the same point height.
  const nv::DmsGeometry geometry = nv::loadDmsGeometry(configOf(o));
  const nv::DmsNetworkConfig* net = placer.select(object, camera, head[0] * kDeg, head[1] * kDeg);
  const double height = net != nullptr ? net->task.pointHeightM
                                       : (object == nv::DmsObject::Ball ? nv::kBallRadiusM : 0.0);
  const auto pin = nv::pixelToGroundPinhole(geometry.view(camera, head[0] * kDeg, head[1] * kDeg),
                                            pixel, height);
  nlohmann::json j = {{"camera", o.camera},
                      {"object", o.object},
                      {"pixel", {pixel.u, pixel.v}},
                      {"image_frame_I", {image.x, image.y}},
                      {"head_deg", {head[0], head[1]}},
                      {"placed", p.placed},
                      {"network", p.placed ? nlohmann::json(p.network) : nlohmann::json()},
                      {"point_height_m", height}};
  if (p.placed) j["ground_R"] = {p.groundR.x(), p.groundR.y()};
  if (pin) j["pinhole_R"] = {pin->x(), pin->y()};
  if (o.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << fmt::format(
        "pixel (u, v) = ({:.2f}, {:.2f}) px  →  {{I}} (x_I, y_I) = ({:.2f}, {:.2f}) px\n", pixel.u,
        pixel.v, image.x, image.y);
    if (p.placed) {
      std::cout << fmt::format("{} in {{R}}: x = {:.4f} m, y = {:.4f} m   (network '{}')\n",
                               o.object, p.groundR.x(), p.groundR.y(), p.network);
    } else {
      std::cerr << fmt::format(
          "naokick-tool: dms: no DMS network serves the {} camera at head yaw {}°, pitch {}° "
          "(dms.yaml: networks, use)\n",
          o.camera, head[0], head[1]);
    }
    if (pin) {
      std::cout << fmt::format("pinhole (no distortion model): x = {:.4f} m, y = {:.4f} m\n",
                               pin->x(), pin->y());
    }
  }
  return p.placed ? 0 : 1;
}

// ---- dms-dataset -------------------------------------------------------------------------

int runDataset(const DmsOptions& o) {
  const nv::DmsConfig cfg = dmsConfig(o);
  const nv::DmsNetworkConfig& net = cfg.network(o.network);
  const nv::DmsGeometry geometry = nv::loadDmsGeometry(configOf(o));
  const fs::path dir = o.out;
  fs::create_directories(dir);
  const struct {
    const char* name;
    int count;
    std::uint64_t seed;
  } sets[] = {{"train", net.dataset.train, net.dataset.seed},
              {"test", net.dataset.test, net.dataset.seed + 1},
              {"eval", net.dataset.eval, net.dataset.seed + 2}};
  std::cout << fmt::format("network '{}': {} (SYNTHETIC camera; detector noise σ = {} px)\n",
                           net.name, net.task.describe(), net.task.pixelNoisePx);
  for (const auto& s : sets) {
    const auto samples = nv::sampleDms(geometry, net.task, s.count, s.seed);
    nv::writeDmsCsv(samples, dir / fmt::format("{}.csv", s.name));
    Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
    for (const auto& x : samples) {
      lo = lo.cwiseMin(x.groundR);
      hi = hi.cwiseMax(x.groundR);
    }
    std::cout << fmt::format(
        "  {:5}: {:5} pairs (seed {}), x_R {:.3f}..{:.3f} m, y_R {:.3f}..{:.3f} m → {}\n", s.name,
        samples.size(), s.seed, lo.x(), hi.x(), lo.y(), hi.y(),
        (dir / fmt::format("{}.csv", s.name)).string());
  }
  return 0;
}

// ---- dms-train ---------------------------------------------------------------------------

/// A one-line progress bar on stderr, redrawn in place on a terminal.
class ProgressBar {
 public:
  ProgressBar(int total, bool enabled) : total_(std::max(total, 1)), enabled_(enabled) {
    tty_ = ::isatty(STDERR_FILENO) != 0;
    start_ = std::chrono::steady_clock::now();
  }
  void update(int it, double loss) {
    if (!enabled_) return;
    const int percent = static_cast<int>(100LL * it / total_);
    if (!tty_ && percent < lastPercent_ + 10 && it != total_) return;  // logs: every 10 %
    lastPercent_ = percent;
    const int filled = percent * 30 / 100;
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    std::fprintf(stderr, "%s[%s%s] %3d%%  iteration %d/%d  loss %.4e  %.1f s%s", tty_ ? "\r" : "",
                 std::string(static_cast<std::size_t>(filled), '#').c_str(),
                 std::string(static_cast<std::size_t>(30 - filled), '.').c_str(), percent, it,
                 total_, loss, s, tty_ ? "" : "\n");
    if (tty_ && it == total_) std::fprintf(stderr, "\n");
  }

 private:
  int total_;
  bool enabled_;
  bool tty_ = false;
  int lastPercent_ = -100;
  std::chrono::steady_clock::time_point start_;
};

void printStats(const char* label, const nv::ErrorStats& s) {
  std::cout << fmt::format(
      "  {:<28} n {:5}  mean [{:+.2f}, {:+.2f}] mm  std [{:.2f}, {:.2f}] mm  p95 |e| [{:.2f}, "
      "{:.2f}] mm\n",
      label, s.count, s.x.mean * 1e3, s.y.mean * 1e3, s.x.std * 1e3, s.y.std * 1e3,
      s.x.p95Abs * 1e3, s.y.p95Abs * 1e3);
}

int runTrain(const DmsOptions& o) {
  const nv::DmsConfig cfg = dmsConfig(o);
  const nv::DmsNetworkConfig& net = cfg.network(o.network);
  const auto train = readSet(o.data, "train");
  const auto test = readSet(o.data, "test");
  dms::TrainOptions t = net.training;
  if (!o.optimizer.empty() && !dms::optimizerFromName(o.optimizer, t.optimizer)) {
    throw UsageError(fmt::format("--optimizer: unknown '{}' (gd or adam)", o.optimizer));
  }
  if (o.iterations >= 0) t.iterations = o.iterations;
  if (o.learningRate > 0.0) t.learningRate = o.learningRate;
  ProgressBar bar(t.iterations, !o.quiet);
  t.progressEvery = std::max(1, t.iterations / 200);
  t.progress = [&](int it, double loss) { bar.update(it, loss); };

  Eigen::MatrixXd X, Y;
  nv::dmsMatrices(net.task, train, X, Y);
  dms::Mlp mlp(net.layers);
  std::cout << fmt::format(
      "training '{}' ({} parameters, layers {}) on {} pairs: {}, η = {}, {} iterations\n", net.name,
      mlp.parameterCount(), fmt::join(net.layers, "-"), train.size(),
      dms::optimizerName(t.optimizer), t.learningRate, t.iterations);
  const auto start = std::chrono::steady_clock::now();
  const dms::TrainResult r = dms::train(mlp, X, Y, t);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const fs::path out = o.out.empty() ? net.weights : fs::path(o.out);
  dms::saveMlp(mlp, out);
  std::cout << fmt::format(
      "loss {:.4e} → {:.4e} in {:.1f} s; kept the lowest, {:.4e} at iteration {}; weights → {}\n",
      r.initialLoss, r.finalLoss, seconds, r.bestLoss, r.bestIteration, out.string());
  printStats("training set",
             nv::evaluate(nv::runEstimator(nv::networkEstimator(mlp, net.task), train), train));
  if (!test.empty()) {
    printStats("test set",
               nv::evaluate(nv::runEstimator(nv::networkEstimator(mlp, net.task), test), test));
  }
  if (!o.lossCsv.empty()) {
    std::ofstream csv(o.lossCsv);
    if (!csv) throw UsageError(fmt::format("cannot write --loss-csv '{}'", o.lossCsv));
    csv << "iteration,loss\n";
    for (const auto& p : r.curve) csv << fmt::format("{},{:.9g}\n", p.iteration, p.loss);
  }
  if (!o.lossPng.empty()) {
    writeLossPlot(
        {{dms::optimizerName(t.optimizer), r.curve}}, o.lossPng,
        fmt::format("Fig. 7: DMS training loss, network '{}' (synthetic data)", net.name));
  }
  return 0;
}

// ---- dms-eval ----------------------------------------------------------------------------

nlohmann::json statsJson(const nv::ErrorStats& s) {
  auto axis = [](const nv::AxisErrorStats& a) {
    return nlohmann::json{
        {"mean_m", a.mean}, {"std_m", a.std}, {"p95_abs_m", a.p95Abs}, {"max_abs_m", a.maxAbs}};
  };
  return {{"count", s.count},
          {"missing", s.missing},
          {"x", axis(s.x)},
          {"y", axis(s.y)},
          {"mean_distance_m", s.meanDistance},
          {"p95_distance_m", s.p95Distance}};
}

struct EvalMethod {
  std::string name;
  nv::GroundEstimator estimator;
};

// The calibrateCamera baseline: calibrates on rendered checkerboards, prints the result and
// returns the method with what dms-eval's JSON says of the calibration.
std::pair<EvalMethod, nlohmann::json> calibratedPinhole(const nv::DmsGeometry& geometry,
                                                        const nv::DmsNetworkConfig& net,
                                                        int images) {
  nv::CalibrationRunOptions copt;
  copt.images = images;
  const auto start = std::chrono::steady_clock::now();
  const nv::CalibrationResult c =
      nv::calibrateFromRenderedBoards(geometry.cameras.of(net.task.camera), copt);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto& d = c.calibration.distortion;
  std::cout << fmt::format(
      "calibrateCamera on {} rendered checkerboards ({} found, {:.1f} s): RMS {:.3f} px, "
      "k1 {:.4f} k2 {:.4f} p1 {:.5f} p2 {:.5f} k3 {:.4f}\n",
      c.imagesRendered, c.usedImages.size(), s, c.rmsPx, d.k1, d.k2, d.p1, d.p2, d.k3);
  nlohmann::json calibJson = {{"images", c.imagesRendered},
                              {"used", c.usedImages.size()},
                              {"rms_px", c.rmsPx},
                              {"k", {d.k1, d.k2, d.p1, d.p2, d.k3}},
                              {"f_px", {c.calibration.intrinsics.fx, c.calibration.intrinsics.fy}},
                              {"c_px", {c.calibration.intrinsics.cx, c.calibration.intrinsics.cy}}};
  return {{"calibrated pinhole", nv::calibratedPinholeEstimator(geometry, net.task, c.calibration)},
          calibJson};
}

// Prints each method's errors on the eval pairs of each region into the table and j["eval"].
void evalRegionTables(const std::vector<EvalMethod>& methods,
                      const std::vector<nv::EstimatorRun>& runs,
                      const std::vector<nv::DmsSample>& eval,
                      const std::vector<nv::GroundRegion>& regions, nlohmann::json& j) {
  for (const nv::GroundRegion& region : regions) {
    std::cout << fmt::format(
        " {} ({}):\n", region.name,
        region.name == "visible region" ? "all eval pairs" : "0.10 ≤ x ≤ 0.25 m, |y| ≤ 0.12 m");
    for (std::size_t i = 0; i < methods.size(); ++i) {
      const nv::ErrorStats s = nv::evaluate(runs[i], eval, &region);
      printStats(methods[i].name.c_str(), s);
      j["eval"][region.name][methods[i].name] = statsJson(s);
    }
  }
}

void writeErrorsCsv(const std::string& path, const std::vector<EvalMethod>& methods,
                    const std::vector<nv::EstimatorRun>& runs,
                    const std::vector<nv::DmsSample>& eval) {
  std::ofstream csv(path);
  if (!csv) throw UsageError(fmt::format("cannot write --errors-csv '{}'", path));
  csv << "x_R,y_R";
  for (const EvalMethod& m : methods) csv << fmt::format(",{0}_x,{0}_y", m.name);
  csv << "\n";
  for (std::size_t k = 0; k < eval.size(); ++k) {
    csv << fmt::format("{:.6f},{:.6f}", eval[k].groundR.x(), eval[k].groundR.y());
    for (const auto& r : runs) {
      if (r.estimates[k]) {
        csv << fmt::format(",{:.6f},{:.6f}", r.estimates[k]->x(), r.estimates[k]->y());
      } else {
        csv << ",,";
      }
    }
    csv << "\n";
  }
}

// Fig. 8: the network's estimate of each test pair it places against the truth.
void writeTestScatter(const std::string& path, const nv::GroundEstimator& network,
                      const std::vector<nv::DmsSample>& test, const std::string& networkName) {
  std::vector<Eigen::Vector2d> truth, estimate;
  const nv::EstimatorRun r = nv::runEstimator(network, test);
  for (std::size_t k = 0; k < test.size(); ++k) {
    if (!r.estimates[k]) continue;
    truth.push_back(test[k].groundR);
    estimate.push_back(*r.estimates[k]);
  }
  writeScatterPlot(truth, estimate, path,
                   fmt::format("Fig. 8: {} test pairs, network '{}' (synthetic data)", truth.size(),
                               networkName));
}

int runEval(const DmsOptions& o) {
  const nv::DmsConfig cfg = dmsConfig(o);
  const nv::DmsNetworkConfig& net = cfg.network(o.network);
  const nv::DmsGeometry geometry = nv::loadDmsGeometry(configOf(o));
  const fs::path weights = o.weights.empty() ? net.weights : fs::path(o.weights);
  const dms::Mlp mlp = dms::loadMlp(weights);
  if (mlp.sizes() != net.layers) {
    throw UsageError(fmt::format("{}: its layers do not match network '{}' in dms.yaml",
                                 weights.string(), net.name));
  }
  const auto eval = readSet(o.data, "eval");
  const auto test = readSet(o.data, "test");

  std::vector<EvalMethod> methods = {{"network", nv::networkEstimator(mlp, net.task)},
                                     {"pinhole", nv::pinholeEstimator(geometry, net.task)}};
  nlohmann::json calibJson;
  if (o.calibrationImages > 0) {
    auto [method, json] = calibratedPinhole(geometry, net, o.calibrationImages);
    methods.push_back(std::move(method));
    calibJson = std::move(json);
  }

  std::vector<nv::GroundRegion> regions = {{"visible region", -1e9, 1e9, 1e9}};
  if (net.task.camera == nv::Camera::Bottom) regions.push_back(nv::kickReachRegion());

  nlohmann::json j = {{"network", net.name},
                      {"task", net.task.describe()},
                      {"weights", weights.string()},
                      {"data", o.data},
                      {"synthetic", true},
                      {"paper", {{"mean_m", {0.00339, 0.00566}}, {"std_m", {0.02786, 0.02540}}}}};
  if (!calibJson.is_null()) j["calibration"] = calibJson;
  std::cout << fmt::format("DMS '{}' — {} — SYNTHETIC data ({} eval pairs, {} test pairs)\n",
                           net.name, net.task.describe(), eval.size(), test.size());
  std::cout << "  paper (real NAO, 20 trials): mean [3.39, 5.66] mm, std [27.86, 25.40] mm\n";
  std::vector<nv::EstimatorRun> runs;
  for (const EvalMethod& m : methods) runs.push_back(nv::runEstimator(m.estimator, eval));
  evalRegionTables(methods, runs, eval, regions, j);
  std::cout << " test set (the paper's 20 trials):\n";
  for (const EvalMethod& m : methods) {
    const nv::ErrorStats s = nv::evaluate(nv::runEstimator(m.estimator, test), test);
    printStats(m.name.c_str(), s);
    j["test"][m.name] = statsJson(s);
  }
  if (!o.errorsCsv.empty()) writeErrorsCsv(o.errorsCsv, methods, runs, eval);
  if (!o.scatter.empty()) writeTestScatter(o.scatter, methods.front().estimator, test, net.name);
  if (o.json) std::cout << j.dump(2) << "\n";
  return 0;
}

}  // namespace

void addDmsCommands(CLI::App& app, std::function<int()>& run) {
  auto o = std::make_shared<DmsOptions>();
  auto configOpt = [&](CLI::App* c) {
    c->add_option("--config", o->configDir, "config directory (dms.yaml, camera.yaml, the model)");
    c->add_option("--robot", o->robot,
                  "BODY,HEAD: that robot's override folders (config/robots/) over the defaults");
  };

  CLI::App* dms =
      app.add_subcommand("dms", "one pixel of the ball or the target → its ground point in {R}");
  configOpt(dms);
  dms->add_option("--camera", o->camera, "top | bottom")->default_val("bottom");
  dms->add_option("--object", o->object, "ball | target")->default_val("ball");
  dms->add_option("--pixel", o->pixel, "u,v: column,row on the 640×480 image (OpenCV)")->required();
  dms->add_option("--head", o->head, "head yaw,pitch in degrees")->default_val("0,25");
  dms->add_flag("--json", o->json, "JSON output (also gives the paper's {I} coordinates)");
  dms->callback([&run, o] { run = [o] { return runDms(*o); }; });

  CLI::App* ds = app.add_subcommand(
      "dms-dataset", "make a network's training, test and evaluation pairs (synthetic camera)");
  configOpt(ds);
  ds->add_option("--network", o->network, "a network of dms.yaml (bottom, top, bottom_head)")
      ->required();
  ds->add_option("--out", o->out, "directory for train.csv, test.csv, eval.csv")->required();
  ds->callback([&run, o] { run = [o] { return runDataset(*o); }; });

  CLI::App* tr = app.add_subcommand("dms-train", "train a network on dms-dataset's pairs (Fig. 7)");
  configOpt(tr);
  tr->add_option("--network", o->network, "a network of dms.yaml")->required();
  tr->add_option("--data", o->data, "dms-dataset's directory")->required();
  tr->add_option("--out", o->out, "weights file (default: the network's weights in dms.yaml)");
  tr->add_option("--optimizer", o->optimizer, "gd (the paper's gradient descent) | adam");
  tr->add_option("--iterations", o->iterations, "full-batch iterations (default: dms.yaml)")
      ->check(CLI::Range(1, 100000000));
  tr->add_option("--learning-rate", o->learningRate, "η (default: dms.yaml)")
      ->check(finiteIn(1e-12, 10.0));
  tr->add_option("--loss-csv", o->lossCsv, "write the loss curve as CSV");
  tr->add_option("--loss-png", o->lossPng, "write the loss curve as PNG (the paper's Fig. 7)");
  tr->add_flag("--quiet", o->quiet, "no progress bar");
  tr->callback([&run, o] { run = [o] { return runTrain(*o); }; });

  CLI::App* ev =
      app.add_subcommand("dms-eval", "the DMS error table beside the pinhole baselines (Fig. 8)");
  configOpt(ev);
  ev->add_option("--network", o->network, "a network of dms.yaml")->required();
  ev->add_option("--data", o->data, "dms-dataset's directory")->required();
  ev->add_option("--weights", o->weights, "weights file (default: the network's in dms.yaml)");
  ev->add_option("--calibration-images", o->calibrationImages,
                 "checkerboards for the calibrateCamera baseline (0: skip it)")
      ->check(CLI::Range(0, 1000))
      ->default_val(20);
  ev->add_option("--scatter", o->scatter, "PNG of true vs estimated test positions (Fig. 8)");
  ev->add_option("--errors-csv", o->errorsCsv, "every eval pair's truth and estimates as CSV");
  ev->add_flag("--json", o->json, "the table as JSON too");
  ev->callback([&run, o] { run = [o] { return runEval(*o); }; });
}

}  // namespace naokick::tool

#include "naokick/vision_offline/dms_dataset.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>

#include "naokick/model/robot.hpp"

namespace naokick::vision {

CameraView DmsGeometry::view(Camera camera, double headYawRad, double headPitchRad) const {
  return {cameras.of(camera), cameraInRobot(model, standPosture, camera, headYawRad, headPitchRad)};
}

DmsGeometry loadDmsGeometry(const config::ConfigDir& configDir) {
  const model::Robot robot = model::loadRobot(configDir);
  return {robot.model, robot.standRad, readCameraConfig(configDir.load("camera.yaml"))};
}

std::vector<DmsSample> sampleDms(const DmsGeometry& geometry, const DmsTask& task, int count,
                                 std::uint64_t seed) {
  if (count < 0) throw std::invalid_argument("sampleDms: count must not be negative");
  std::mt19937_64 rng(seed);
  const Intrinsics& k = geometry.cameras.of(task.camera).intrinsics;
  std::uniform_real_distribution<double> du(task.marginPx, k.width - 1.0 - task.marginPx);
  std::uniform_real_distribution<double> dv(task.marginPx, k.height - 1.0 - task.marginPx);
  std::uniform_real_distribution<double> dyaw(task.headYawMinRad, task.headYawMaxRad);
  std::uniform_real_distribution<double> dpitch(task.headPitchMinRad, task.headPitchMaxRad);
  std::normal_distribution<double> noise(0.0, 1.0);

  // A fixed-pose task has one camera view; only the head-pose task needs one per sample.
  const CameraView fixedView = geometry.view(task.camera, task.headYawRad, task.headPitchRad);
  std::vector<DmsSample> out;
  out.reserve(static_cast<std::size_t>(count));
  const long maxTries = 200L * count + 1000;
  for (long tries = 0; static_cast<int>(out.size()) < count; ++tries) {
    if (tries > maxTries) {
      throw std::invalid_argument(fmt::format(
          "sampleDms: the {} sees too little ground within {} m ({} of {} samples found)",
          task.describe(), task.maxDistanceM, out.size(), count));
    }
    DmsSample s;
    s.headYawRad = task.headPoseInput ? dyaw(rng) : task.headYawRad;
    s.headPitchRad = task.headPoseInput ? dpitch(rng) : task.headPitchRad;
    s.truePixel = {du(rng), dv(rng)};
    const double nu = noise(rng);
    const double nv = noise(rng);
    const auto ground = pixelToGroundUndistorted(
        task.headPoseInput ? geometry.view(task.camera, s.headYawRad, s.headPitchRad) : fixedView,
        s.truePixel, task.pointHeightM);
    if (!ground || ground->head<2>().norm() > task.maxDistanceM) continue;
    s.groundR = ground->head<2>();
    s.pixel = {s.truePixel.u + task.pixelNoisePx * nu, s.truePixel.v + task.pixelNoisePx * nv};
    out.push_back(s);
  }
  return out;
}

Eigen::VectorXd dmsInput(const DmsTask& task, const Pixel& pixel, double headYawRad,
                         double headPitchRad) {
  const ImagePoint p = pixelToImageFrame(pixel);
  Eigen::VectorXd in(task.headPoseInput ? 4 : 2);
  in(0) = p.x;
  in(1) = p.y;
  if (task.headPoseInput) {
    in(2) = headYawRad;
    in(3) = headPitchRad;
  }
  return in;
}

void dmsMatrices(const DmsTask& task, const std::vector<DmsSample>& samples,
                 Eigen::MatrixXd& inputs, Eigen::MatrixXd& targets) {
  const auto n = static_cast<Eigen::Index>(samples.size());
  inputs.resize(n, task.headPoseInput ? 4 : 2);
  targets.resize(n, 2);
  for (Eigen::Index i = 0; i < n; ++i) {
    const DmsSample& s = samples[static_cast<std::size_t>(i)];
    inputs.row(i) = dmsInput(task, s.pixel, s.headYawRad, s.headPitchRad).transpose();
    targets.row(i) = s.groundR.transpose();
  }
}

namespace {

constexpr const char* kCsvHeader = "u,v,x_I,y_I,head_yaw_rad,head_pitch_rad,x_R,y_R,u_true,v_true";

}  // namespace

void writeDmsCsv(const std::vector<DmsSample>& samples, const std::filesystem::path& file) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error(fmt::format("{}: cannot be written", file.string()));
  out << kCsvHeader << "\n";
  for (const DmsSample& s : samples) {
    const ImagePoint p = pixelToImageFrame(s.pixel);
    out << fmt::format(
        "{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}\n",
        s.pixel.u, s.pixel.v, p.x, p.y, s.headYawRad, s.headPitchRad, s.groundR.x(), s.groundR.y(),
        s.truePixel.u, s.truePixel.v);
  }
  if (!out) throw std::runtime_error(fmt::format("{}: write failed", file.string()));
}

std::vector<DmsSample> readDmsCsv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot be read", file.string()));
  std::string line;
  if (!std::getline(in, line) || line != kCsvHeader) {
    throw std::runtime_error(fmt::format(
        "{}: line 1: the header is not '{}' (not a DMS data file?)", file.string(), kCsvHeader));
  }
  std::vector<DmsSample> out;
  for (int lineNo = 2; std::getline(in, line); ++lineNo) {
    if (line.empty()) continue;
    double v[10];
    std::istringstream fields(line);
    std::string field;
    int n = 0;
    while (std::getline(fields, field, ',')) {
      if (n == 10) break;
      std::size_t used = 0;
      try {
        v[n] = std::stod(field, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != field.size() || field.empty() || !std::isfinite(v[n])) {
        throw std::runtime_error(fmt::format("{}: line {}: field {} '{}' is not a finite number",
                                             file.string(), lineNo, n + 1, field));
      }
      ++n;
    }
    if (n != 10 || std::getline(fields, field, ',')) {
      throw std::runtime_error(
          fmt::format("{}: line {}: expected 10 fields ({})", file.string(), lineNo, kCsvHeader));
    }
    DmsSample s;
    s.pixel = {v[0], v[1]};
    s.headYawRad = v[4];
    s.headPitchRad = v[5];
    s.groundR = {v[6], v[7]};
    s.truePixel = {v[8], v[9]};
    out.push_back(s);
  }
  return out;
}

}  // namespace naokick::vision

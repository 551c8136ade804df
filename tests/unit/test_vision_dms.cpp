// The DMS around the network: the synthetic pairs, their CSV files, the error statistics,
// dms.yaml and the shipped weights (config/dms/), which must still be as accurate as docs/dms.md
// says on pairs they were not trained on.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "naokick/config/config_error.hpp"
#include "naokick/dms/mlp_io.hpp"
#include "naokick/vision/dms_config.hpp"
#include "naokick/vision/dms_placer.hpp"
#include "naokick/vision_offline/dms_evaluation.hpp"

namespace nv = naokick::vision;
namespace fs = std::filesystem;

namespace {

const fs::path kConfigDir = NAOKICK_CONFIG_DIR;
constexpr double kDeg = std::numbers::pi / 180.0;

const nv::DmsGeometry& geometry() {
  static const nv::DmsGeometry g = nv::loadDmsGeometry(kConfigDir);
  return g;
}

const nv::DmsConfig& dmsConfig() {
  static const nv::DmsConfig c = nv::loadDmsConfig(kConfigDir / "dms.yaml");
  return c;
}

fs::path tempFile(const std::string& name) {
  return fs::temp_directory_path() / ("naokick_dms_" + std::to_string(::getpid()) + "_" + name);
}

std::string readFile(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), {}};
}

/// dms.yaml with one substring replaced; the ConfigError's text ("no error" if it loads).
std::string configError(const std::string& from, const std::string& to) {
  std::string text = readFile(kConfigDir / "dms.yaml");
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos == std::string::npos) return "pattern not found";
  text.replace(pos, from.size(), to);
  const fs::path file = tempFile("dms.yaml");
  std::ofstream(file) << text;
  std::string what = "no error";
  try {
    nv::loadDmsConfig(file);
  } catch (const naokick::config::ConfigError& e) {
    what = e.what();
  }
  fs::remove(file);
  return what;
}

}  // namespace

TEST(VisionDms, SamplesAreExactProjectionsPlusTheModelledNoise) {
  const nv::DmsTask task = dmsConfig().network("bottom").task;
  const auto samples = nv::sampleDms(geometry(), task, 2000, 5);
  ASSERT_EQ(samples.size(), 2000U);
  double sumSq = 0.0;
  for (const auto& s : samples) {
    const nv::CameraView view = geometry().view(task.camera, s.headYawRad, s.headPitchRad);
    const auto px =
        nv::projectToPixel(view, Eigen::Vector3d(s.groundR.x(), s.groundR.y(), task.pointHeightM));
    ASSERT_TRUE(px.has_value());
    EXPECT_NEAR(px->u, s.truePixel.u, 1e-6);
    EXPECT_NEAR(px->v, s.truePixel.v, 1e-6);
    EXPECT_GE(s.truePixel.u, 0.0);
    EXPECT_LE(s.truePixel.u, 639.0);
    EXPECT_GE(s.truePixel.v, 0.0);
    EXPECT_LE(s.truePixel.v, 479.0);
    EXPECT_LE(s.groundR.norm(), task.maxDistanceM);
    EXPECT_GT(s.groundR.x(), 0.05) << "the bottom camera looks ahead of the feet";
    sumSq += std::pow(s.pixel.u - s.truePixel.u, 2) + std::pow(s.pixel.v - s.truePixel.v, 2);
  }
  const double sigma = std::sqrt(sumSq / (2.0 * static_cast<double>(samples.size())));
  EXPECT_NEAR(sigma, task.pixelNoisePx, 0.01);
}

TEST(VisionDms, SamplingIsDeterministicPerSeed) {
  const nv::DmsTask task = dmsConfig().network("top").task;
  const auto a = nv::sampleDms(geometry(), task, 50, 7);
  const auto b = nv::sampleDms(geometry(), task, 50, 7);
  const auto c = nv::sampleDms(geometry(), task, 50, 8);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].pixel.u, b[i].pixel.u);
    EXPECT_EQ(a[i].groundR.x(), b[i].groundR.x());
  }
  EXPECT_NE(a[0].pixel.u, c[0].pixel.u);
  for (const auto& s : a) EXPECT_LE(s.groundR.norm(), task.maxDistanceM);
}

TEST(VisionDms, HeadPoseSamplesSpanTheHeadRange) {
  const nv::DmsTask task = dmsConfig().network("bottom_head").task;
  const auto s = nv::sampleDms(geometry(), task, 500, 3);
  double yawLo = 1e9, yawHi = -1e9;
  for (const auto& x : s) {
    EXPECT_GE(x.headYawRad, task.headYawMinRad);
    EXPECT_LE(x.headYawRad, task.headYawMaxRad);
    EXPECT_GE(x.headPitchRad, task.headPitchMinRad);
    EXPECT_LE(x.headPitchRad, task.headPitchMaxRad);
    yawLo = std::min(yawLo, x.headYawRad);
    yawHi = std::max(yawHi, x.headYawRad);
  }
  EXPECT_LT(yawLo, task.headYawMinRad + 5 * kDeg);
  EXPECT_GT(yawHi, task.headYawMaxRad - 5 * kDeg);
  Eigen::MatrixXd in, out;
  nv::dmsMatrices(task, s, in, out);
  EXPECT_EQ(in.cols(), 4);
  EXPECT_DOUBLE_EQ(in(0, 0), 480.0 - s[0].pixel.v);  // x_I
  EXPECT_DOUBLE_EQ(in(0, 1), 320.0 - s[0].pixel.u);  // y_I
  EXPECT_DOUBLE_EQ(in(0, 2), s[0].headYawRad);
}

TEST(VisionDms, CameraThatSeesNoGroundIsAClearError) {
  nv::DmsTask task = dmsConfig().network("top").task;
  task.headPitchRad = -35 * kDeg;  // looking up: nothing of the ground within 6 m
  try {
    nv::sampleDms(geometry(), task, 10, 1);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sees too little ground"), std::string::npos) << e.what();
  }
}

TEST(VisionDms, CsvRoundTripIsExact) {
  const auto a = nv::sampleDms(geometry(), dmsConfig().network("bottom").task, 30, 2);
  const fs::path file = tempFile("pairs.csv");
  nv::writeDmsCsv(a, file);
  const auto b = nv::readDmsCsv(file);
  fs::remove(file);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].pixel.u, b[i].pixel.u);
    EXPECT_EQ(a[i].pixel.v, b[i].pixel.v);
    EXPECT_EQ(a[i].groundR, b[i].groundR);
    EXPECT_EQ(a[i].truePixel.v, b[i].truePixel.v);
  }
}

TEST(VisionDms, MalformedCsvNamesFileLineAndField) {
  const fs::path file = tempFile("bad.csv");
  auto error = [&](const std::string& text) {
    std::ofstream(file) << text;
    try {
      nv::readDmsCsv(file);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string header = "u,v,x_I,y_I,head_yaw_rad,head_pitch_rad,x_R,y_R,u_true,v_true\n";
  EXPECT_NE(error("a,b\n").find("line 1: the header"), std::string::npos);
  EXPECT_NE(
      error(header + "1,2,3,4,5,6,7,8,9,10\n1,2,x,4,5,6,7,8,9,10\n").find("line 3: field 3 'x'"),
      std::string::npos);
  EXPECT_NE(error(header + "1,2,3\n").find("line 2: expected 10 fields"), std::string::npos);
  EXPECT_NE(error(header + "1,2,3,4,5,6,7,8,9,nan\n").find("not a finite number"),
            std::string::npos);
  EXPECT_NE(error("").find("line 1: the header"), std::string::npos) << "an empty file";
  EXPECT_EQ(error(header), "no error") << "a header alone is an empty set";
  fs::remove(file);
  try {
    nv::readDmsCsv(tempFile("missing.csv"));
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot be read"), std::string::npos);
  }
}

TEST(VisionDms, ErrorStatsPerAxis) {
  std::vector<Eigen::Vector2d> e;
  for (int i = 1; i <= 20; ++i) e.emplace_back(0.001 * i, -0.002);
  const nv::ErrorStats s = nv::errorStats(e, 3);
  EXPECT_EQ(s.count, 20);
  EXPECT_EQ(s.missing, 3);
  EXPECT_NEAR(s.x.mean, 0.0105, 1e-12);
  EXPECT_NEAR(s.x.std, 0.001 * std::sqrt((20.0 * 20.0 - 1.0) / 12.0), 1e-12);
  EXPECT_NEAR(s.x.p95Abs, 0.019, 1e-12);  // nearest rank: the 19th of 20
  EXPECT_NEAR(s.x.maxAbs, 0.020, 1e-12);
  EXPECT_NEAR(s.y.mean, -0.002, 1e-12);
  EXPECT_NEAR(s.y.std, 0.0, 1e-12);
  EXPECT_NEAR(s.y.p95Abs, 0.002, 1e-12);
}

TEST(VisionDms, ConfigErrorsNameTheKey) {
  EXPECT_EQ(configError("camera: top", "camera: top"), "no error");
  EXPECT_NE(configError("camera: top", "camera: side").find("unknown camera 'side'"),
            std::string::npos);
  EXPECT_NE(configError("layers: [2, 4, 8, 4, 2]", "layers: [3, 4, 2]").find("must start with 2"),
            std::string::npos);
  EXPECT_NE(configError("layers: [4, 16, 16, 16, 2]", "layers: [4, 16, 99, 2]")
                .find("a layer of 99 is outside"),
            std::string::npos);
  EXPECT_NE(
      configError("target: [top_wide, top]", "target: [sideways]").find("names network 'sideways'"),
      std::string::npos);
  EXPECT_NE(configError("optimizer: adam", "optimizer: sgd").find("unknown optimizer 'sgd'"),
            std::string::npos);
  EXPECT_NE(configError("max_distance_m: 1.5", "max_distance_m: -1").find("max_distance_m"),
            std::string::npos);
  EXPECT_NE(configError("head_pitch_range_deg: [5, 29]", "head_pitch_range_deg: [29, 5]")
                .find("min is above max"),
            std::string::npos);
}

TEST(VisionDms, PlacerChoosesTheNetworkForCameraAndHeadPose) {
  const nv::DmsPlacer placer(dmsConfig());
  const auto* fixed = placer.select(nv::DmsObject::Ball, nv::Camera::Bottom, 0.0, 25 * kDeg);
  ASSERT_NE(fixed, nullptr);
  EXPECT_EQ(fixed->name, "bottom_wide");
  const auto* head = placer.select(nv::DmsObject::Ball, nv::Camera::Bottom, 10 * kDeg, 20 * kDeg);
  ASSERT_NE(head, nullptr);
  EXPECT_EQ(head->name, "bottom_head");
  EXPECT_EQ(placer.select(nv::DmsObject::Ball, nv::Camera::Bottom, 60 * kDeg, 20 * kDeg), nullptr);
  EXPECT_EQ(placer.select(nv::DmsObject::Ball, nv::Camera::Top, 0.0, 25 * kDeg), nullptr);
  const auto* target = placer.select(nv::DmsObject::Target, nv::Camera::Top, 0.0, 25 * kDeg);
  ASSERT_NE(target, nullptr);
  EXPECT_EQ(target->name, "top_wide");
  const nv::DmsPlacement none =
      placer.place(nv::DmsObject::Target, nv::Camera::Top, {320, 240}, 0.0, 10 * kDeg);
  EXPECT_FALSE(none.placed);
}

namespace {

/// The shipped weights of `name` on fresh pairs (a seed none of the datasets uses).
nv::ErrorStats shippedError(const std::string& name, const nv::GroundRegion* region,
                            bool pinhole = false) {
  const nv::DmsNetworkConfig& c = dmsConfig().network(name);
  const naokick::dms::Mlp net = naokick::dms::loadMlp(c.weights);
  const auto samples = nv::sampleDms(geometry(), c.task, 3000, 4242);
  const auto estimator =
      pinhole ? nv::pinholeEstimator(geometry(), c.task) : nv::networkEstimator(net, c.task);
  return nv::evaluate(nv::runEstimator(estimator, samples), samples, region);
}

}  // namespace

// Guards of the figures in docs/dms.md (synthetic data), with headroom: a retrained or broken
// weight file that is clearly worse fails here.
TEST(VisionDms, ShippedPaperNetworkIsWithinFiveMillimetres) {
  const nv::ErrorStats s = shippedError("bottom", nullptr);
  EXPECT_EQ(s.missing, 0);
  EXPECT_LT(s.x.std, 0.005);
  EXPECT_LT(s.y.std, 0.005);
}

TEST(VisionDms, ShippedWideNetworkMeetsTheKickReachAim) {
  const nv::GroundRegion reach = nv::kickReachRegion();
  const nv::ErrorStats kick = shippedError("bottom_wide", &reach);
  EXPECT_GT(kick.count, 400);
  EXPECT_LT(kick.x.std, 0.0015);
  EXPECT_LT(kick.y.std, 0.0015);
  const nv::ErrorStats all = shippedError("bottom_wide", nullptr);
  const nv::ErrorStats pin = shippedError("bottom_wide", nullptr, true);
  EXPECT_LT(all.x.std, 0.005);
  EXPECT_LT(all.y.std, 0.005);
  EXPECT_LT(all.y.std, pin.y.std) << "the network learns the distortion the pinhole ignores";
}

TEST(VisionDms, ShippedTargetAndHeadPoseNetworksPlaceTheirPoints) {
  const nv::ErrorStats top = shippedError("top", nullptr);
  EXPECT_EQ(top.missing, 0);
  EXPECT_LT(top.p95Distance, 0.25) << "far targets within 6 m";
  const nv::ErrorStats head = shippedError("bottom_head", nullptr);
  EXPECT_LT(head.p95Distance, 0.03);
}

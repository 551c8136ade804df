// fakelola: a stand-in for the NAO v6's LoLA socket server, for running and testing the motion
// module without a robot. Parse → the body (echo, replay or the MuJoCo body) → serve → report.
// See fakelola --help.

#include <spdlog/spdlog.h>

#include <fstream>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include "naokick/config/number_list.hpp"
#include "naokick/config/yaml_reader.hpp"
#include "naokick/fakelola/echo_source.hpp"
#include "naokick/fakelola/fault_spec.hpp"
#include "naokick/fakelola/replay_source.hpp"
#include "naokick/fakelola/report.hpp"
#include "naokick/fakelola/server.hpp"
#include "naokick/model/joint_limits.hpp"
#include "naokick/physics/push.hpp"
#include "naokick/physics/sim_scene.hpp"
#include "naokick/physics/sim_source.hpp"
#include "naokick/sim_camera/sim_camera.hpp"
#include "options.hpp"

namespace fl = naokick::fakelola;
namespace ph = naokick::physics;

namespace {

/// The ball's place from --ball "x,y" or a scenario file (`ball_xy_m: [x, y]`), in {R}.
Eigen::Vector2d ballPlace(const std::string& ball, const std::string& scenario) {
  if (!scenario.empty()) {
    const auto v = naokick::config::YamlNode::load(scenario).numbers("ball_xy_m", 2);
    return {v[0], v[1]};
  }
  const auto v = naokick::config::parseNumberList(ball, 2, "--ball (x,y in m)");
  return {v[0], v[1]};
}

/// --push's and each --push-at's, in that order. Throws std::invalid_argument naming the bad one.
std::vector<ph::Push> pushesOf(const fl::FakelolaOptions& o) {
  std::vector<ph::Push> pushes;
  if (!o.push.empty()) pushes.push_back(ph::parseFramePush(o.push));
  for (const std::string& spec : o.pushAt) pushes.push_back(ph::parsePushAt(spec));
  return pushes;
}

/// What answers the module. Throws (config::ConfigError, std::invalid_argument, a bad log).
std::unique_ptr<fl::SensorSource> makeBody(fl::FakelolaOptions& o,
                                           const naokick::model::JointLimits& limits,
                                           ph::SimSource*& sim) {
  std::unique_ptr<fl::SensorSource> source;
  if (o.sim) {
    const std::vector<ph::Push> pushes = pushesOf(o);  // refused before the scene is built
    auto s = std::make_unique<ph::SimSource>(ph::loadSimScene(o.configDir),
                                             ballPlace(o.ball, o.scenarioPath),
                                             fl::ChestPresses(o.chestPresses));
    if (!o.modelPath.empty() && !s->body().saveXml(o.modelPath))
      throw std::runtime_error("cannot write the model to '" + o.modelPath + "'");
    if (!o.tracePath.empty()) s->keepTrace(20000);  // 4 min of frames, reserved up front
    for (const ph::Push& p : pushes) s->addPush(p);
    if (!o.target.empty()) {
      const auto t = naokick::config::parseNumberList(o.target, 2, "--target (x,y in m)");
      s->setTarget({t[0], t[1]});
    }
    sim = s.get();
    if (o.cameraImage.empty()) {
      source = std::move(s);
    } else {
      namespace cam = naokick::sim_camera;
      source = std::make_unique<cam::SimSourceWithCamera>(
          std::move(s), std::make_unique<cam::SimCamera>(
                            o.configDir, cam::SimCameraOptions{o.cameraImage, o.cameraEvery}));
    }
    o.server.mode = "sim";
  } else if (!o.replayPath.empty()) {
    source = std::make_unique<fl::ReplaySource>(o.replayPath, o.loop);
    o.server.mode = "replay";
  } else {
    source = std::make_unique<fl::EchoSource>(limits, fl::ChestPresses(o.chestPresses));
    o.server.mode = "echo";
  }
  if (!o.robotIds.empty()) {
    const auto comma = o.robotIds.find(',');
    if (comma == std::string::npos)
      throw std::invalid_argument("--robot-ids: '" + o.robotIds + "' is not BODY,HEAD");
    source->nameRobot(o.robotIds.substr(0, comma), o.robotIds.substr(comma + 1));
  }
  return source;
}

/// --faults FILE's and then each --fault's. Throws std::invalid_argument naming the bad one.
std::vector<fl::Fault> faultsOf(const fl::FakelolaOptions& o) {
  std::vector<fl::Fault> faults;
  if (!o.faultsPath.empty()) faults = fl::loadFaults(o.faultsPath);
  for (const std::string& spec : o.faultSpecs) faults.push_back(fl::parseFault(spec));
  return faults;
}

bool writeJson(const std::string& path, const nlohmann::json& j, const char* what) {
  if (path.empty()) return true;
  std::ofstream out(path);
  out << j.dump(2) << "\n";
  if (!out) std::cerr << "fakelola: cannot write the " << what << " '" << path << "'\n";
  return static_cast<bool>(out);
}

/// After the client: the physics body's outcome, its trace and the reports.
int report(const fl::FakelolaOptions& o, const fl::Report& report, ph::SimSource* sim) {
  std::cout << fl::toText(report) << std::flush;
  if (sim != nullptr) {
    if (o.afterClientS > 0.0 && report.stopReason == "client_disconnected")
      sim->runWithoutClient(o.afterClientS);
    const ph::SimOutcome outcome = sim->outcome();
    std::cout << ph::toText(outcome) << std::flush;
    if (!o.tracePath.empty() && !sim->writeTrace(o.tracePath)) {
      std::cerr << "fakelola: cannot write the trace '" << o.tracePath << "'\n";
      return 1;
    }
    if (!writeJson(o.outcomePath, ph::toJson(outcome), "outcome")) return 1;
  }
  return writeJson(o.reportPath, fl::toJson(report), "report") ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  fl::FakelolaOptions o;
  if (const auto code = fl::parseOptions(argc, argv, o)) return *code;
  try {
    o.server.faults = faultsOf(o);
  } catch (const std::exception& e) {
    std::cerr << "fakelola: " << e.what() << "\n";
    return 2;
  }
  naokick::model::JointLimits limits;
  std::unique_ptr<fl::SensorSource> source;
  ph::SimSource* sim = nullptr;
  try {
    limits = naokick::model::loadJointLimits(o.configDir + "/joints.yaml");
    source = makeBody(o, limits, sim);
  } catch (const std::exception& e) {
    std::cerr << "fakelola: " << (o.sim ? "--sim: " : "") << e.what() << "\n";
    return 2;
  }
  fl::Report served;
  try {
    fl::Server server(o.server, *source, limits);
    spdlog::info("fakelola ({}) serving '{}'", o.server.mode, o.server.socketPath);
    served = server.run();
  } catch (const std::exception& e) {
    std::cerr << "fakelola: " << e.what() << "\n";
    return 1;
  }
  return report(o, served, sim);
}

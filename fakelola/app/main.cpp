// fakelola: a stand-in for the NAO v6's LoLA socket server, for running and testing the motion
// module without a robot. See fakelola --help.

#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "naokick/config/joint_limits.hpp"
#include "naokick/config/number_list.hpp"
#include "naokick/config/yaml_reader.hpp"
#include "naokick/fakelola/echo_source.hpp"
#include "naokick/fakelola/replay_source.hpp"
#include "naokick/fakelola/report.hpp"
#include "naokick/fakelola/server.hpp"
#include "naokick/physics/sim_scene.hpp"
#include "naokick/physics/sim_source.hpp"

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

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "fakelola: a stand-in for the NAO v6's LoLA socket (83 Hz sensor frames over a Unix socket)"};
  fl::ServerOptions server;
  std::string configDir = naokick::config::defaultConfigDir().string();
  std::string replayPath;
  std::string reportPath;
  std::vector<std::uint64_t> chestPresses;
  bool echo = false;
  bool sim = false;
  std::string ball = "0.15,-0.05";
  std::string scenarioPath;
  std::string outcomePath;
  std::string modelPath;
  double afterClientS = 0.0;
  std::string tracePath;
  bool loop = false;

  app.add_option("--socket", server.socketPath, "Unix socket to serve")->capture_default_str();
  auto* echoOpt =
      app.add_flag("--echo", echo, "kinematic body that follows the commands (the default)");
  auto* replayOpt =
      app.add_option("--replay", replayPath, "send the sensor frames of this frame log instead");
  replayOpt->excludes(echoOpt);
  auto* simOpt = app.add_flag(
      "--sim", sim, "a MuJoCo physics body (config/physics.yaml) behind the socket, with a ball");
  simOpt->excludes(echoOpt)->excludes(replayOpt);
  auto* ballOpt = app.add_option("--ball", ball, "with --sim: the ball's place x,y in {R}, m")
                      ->capture_default_str()
                      ->needs(simOpt);
  app.add_option("--scenario", scenarioPath,
                 "with --sim: a YAML file with `ball_xy_m: [x, y]` instead of --ball")
      ->needs(simOpt)
      ->excludes(ballOpt);
  app.add_option("--outcome", outcomePath,
                 "with --sim: write the kick's outcome (ball direction, speed, distance; fall) "
                 "as JSON to this file")
      ->needs(simOpt);
  app.add_option("--trace", tracePath,
                 "with --sim: write one CSV row a frame (torso, ankles, ball, CoM, tilt)")
      ->needs(simOpt);
  auto* afterClientOpt =
      app.add_option("--after-client-s", afterClientS,
                     "with --sim and --exit-on-disconnect: when the client has gone, go on "
                     "simulating this long with its last command held, as LoLA holds it")
          ->check(CLI::Range(0.0, 600.0))
          ->needs(simOpt);
  app.add_option("--write-model", modelPath,
                 "with --sim: write the generated MJCF scene to this file (for MuJoCo's viewer)")
      ->needs(simOpt);
  app.add_flag("--loop", loop, "with --replay: start again at the end instead of stopping")
      ->needs(replayOpt);
  app.add_option("--press-chest-at", chestPresses,
                 "chest button pressed for frames FRAME..FRAME+9 (frames since the first client; "
                 "repeatable)")
      ->excludes(replayOpt);
  app.add_option("--record", server.recordPath,
                 "write every frame sent and received to this frame log");
  app.add_option("--frames", server.maxFrames, "stop after sending this many frames (0: never)");
  auto* exitOpt = app.add_flag("--exit-on-disconnect", server.exitOnDisconnect,
                               "stop when the client goes away");
  afterClientOpt->needs(exitOpt);  // without it fakelola waits for the next client instead
  auto* lockstepOpt = app.add_flag("--lockstep", server.lockstep,
                                   "send each frame as soon as the previous one was answered, not "
                                   "every 12 ms (for a simulator stepped once per reply)");
  app.add_option_function<std::int64_t>(
         "--lockstep-timeout-ms",
         [&server](std::int64_t ms) { server.lockstepTimeout = std::chrono::milliseconds(ms); },
         "with --lockstep: send the next frame anyway (a missed cycle) after this long without "
         "a reply (default 1000)")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{3600000}))
      ->needs(lockstepOpt);
  app.add_option("--report", reportPath, "write the report as JSON to this file");
  app.add_option("--config", configDir, "directory with joints.yaml")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  (void)echo;  // echo is what happens without --replay

  naokick::config::JointLimits limits;
  const std::string jointsFile = configDir + "/joints.yaml";
  try {
    limits = naokick::config::loadJointLimits(jointsFile);
  } catch (const std::exception& e) {
    std::cerr << "fakelola: bad config: " << e.what() << "\n";
    return 2;
  }

  std::unique_ptr<fl::SensorSource> source;
  ph::SimSource* simSource = nullptr;
  if (sim) {
    try {
      const ph::SimScene scene = ph::loadSimScene(configDir);
      auto s = std::make_unique<ph::SimSource>(scene, ballPlace(ball, scenarioPath),
                                               fl::ChestPresses(chestPresses));
      if (!modelPath.empty() && !s->body().saveXml(modelPath)) {
        std::cerr << "fakelola: cannot write the model to '" << modelPath << "'\n";
        return 1;
      }
      if (!tracePath.empty()) s->keepTrace(20000);  // 4 min of frames, reserved up front
      simSource = s.get();
      source = std::move(s);
    } catch (const std::exception& e) {
      std::cerr << "fakelola: --sim: " << e.what() << "\n";
      return 2;
    }
    server.mode = "sim";
  } else if (!replayPath.empty()) {
    try {
      source = std::make_unique<fl::ReplaySource>(replayPath, loop);
    } catch (const std::exception& e) {
      std::cerr << "fakelola: " << e.what() << "\n";
      return 2;
    }
    server.mode = "replay";
  } else {
    source = std::make_unique<fl::EchoSource>(limits, fl::ChestPresses(chestPresses));
    server.mode = "echo";
  }

  fl::Report report;
  try {
    fl::Server s(server, *source, limits);
    spdlog::info("fakelola ({}) serving '{}'", server.mode, server.socketPath);
    report = s.run();
  } catch (const std::exception& e) {
    std::cerr << "fakelola: " << e.what() << "\n";
    return 1;
  }

  std::cout << fl::toText(report) << std::flush;
  if (simSource != nullptr && afterClientS > 0.0 && report.stopReason == "client_disconnected")
    simSource->runWithoutClient(afterClientS);
  if (simSource != nullptr) {
    const ph::SimOutcome o = simSource->outcome();
    std::cout << ph::toText(o) << std::flush;
    if (!tracePath.empty() && !simSource->writeTrace(tracePath)) {
      std::cerr << "fakelola: cannot write the trace '" << tracePath << "'\n";
      return 1;
    }
    if (!outcomePath.empty()) {
      std::ofstream out(outcomePath);
      out << ph::toJson(o).dump(2) << "\n";
      if (!out) {
        std::cerr << "fakelola: cannot write the outcome '" << outcomePath << "'\n";
        return 1;
      }
    }
  }
  if (!reportPath.empty()) {
    std::ofstream out(reportPath);
    out << fl::toJson(report).dump(2) << "\n";
    if (!out) {
      std::cerr << "fakelola: cannot write report '" << reportPath << "'\n";
      return 1;
    }
  }
  return 0;
}

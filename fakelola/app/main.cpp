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
#include "naokick/fakelola/echo_source.hpp"
#include "naokick/fakelola/replay_source.hpp"
#include "naokick/fakelola/report.hpp"
#include "naokick/fakelola/server.hpp"

namespace fl = naokick::fakelola;

int main(int argc, char** argv) {
  CLI::App app{
      "fakelola: a stand-in for the NAO v6's LoLA socket (83 Hz sensor frames over a Unix socket)"};
  fl::ServerOptions server;
  std::string configDir = naokick::config::defaultConfigDir().string();
  std::string replayPath;
  std::string reportPath;
  std::vector<std::uint64_t> chestPresses;
  bool echo = false;
  bool loop = false;

  app.add_option("--socket", server.socketPath, "Unix socket to serve")->capture_default_str();
  auto* echoOpt =
      app.add_flag("--echo", echo, "kinematic body that follows the commands (the default)");
  auto* replayOpt =
      app.add_option("--replay", replayPath, "send the sensor frames of this frame log instead");
  replayOpt->excludes(echoOpt);
  app.add_flag("--loop", loop, "with --replay: start again at the end instead of stopping")
      ->needs(replayOpt);
  app.add_option("--press-chest-at", chestPresses,
                 "chest button pressed for frames FRAME..FRAME+9 (frames since the first client; "
                 "repeatable)")
      ->excludes(replayOpt);
  app.add_option("--record", server.recordPath,
                 "write every frame sent and received to this frame log");
  app.add_option("--frames", server.maxFrames, "stop after sending this many frames (0: never)");
  app.add_flag("--exit-on-disconnect", server.exitOnDisconnect, "stop when the client goes away");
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
  if (!replayPath.empty()) {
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

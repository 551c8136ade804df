// naokick-tool: the robot model from the command line. `naokick-tool <command> --help`.
// Exit codes: 0 answered (an unreachable IK target is an answer: "reachable": false), 2 bad
// usage (bad numbers, wrong count, unknown option) or a bad config.

#include <CLI/CLI.hpp>
#include <functional>
#include <iostream>

#include "dms_commands.hpp"
#include "kick_commands.hpp"
#include "kinematics_commands.hpp"
#include "naokick/config/config_error.hpp"
#include "naokick/experiment/experiment_command.hpp"
#include "naokick/jitter/jitter_command.hpp"
#include "naokick/tool/number_list.hpp"
#include "render_command.hpp"
#include "walk_commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"naokick-tool: the NAO v6 model (fk, ik, com), kick and walk planning and the DMS"};
  app.require_subcommand(1);
  std::function<int()> run;
  naokick::tool::addKinematicsCommands(app, run);
  naokick::tool::addKickCommands(app, run);
  naokick::tool::addWalkCommands(app, run);
  naokick::tool::addDmsCommands(app, run);
  naokick::tool::addRenderCommand(app, run);
  naokick::tool::addJitterCommand(app, run);
  naokick::tool::addExperimentCommand(app, run);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "naokick-tool: " << e.what() << "\n";
    return 2;
  }
  try {
    return run ? run() : 2;
  } catch (const naokick::tool::UsageError& e) {
    std::cerr << "naokick-tool: " << e.what() << "\n";
    return 2;
  } catch (const naokick::config::ConfigError& e) {
    std::cerr << "naokick-tool: config: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "naokick-tool: " << e.what() << "\n";
    return 1;
  }
}

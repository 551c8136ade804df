#include "options.hpp"

#include <CLI/CLI.hpp>

#include "naokick/config/config_dir.hpp"

namespace naokick::fakelola {

namespace {

struct BodyOptions {
  CLI::Option* replay;
  CLI::Option* afterClient;
};

/// Which body answers and what the physics body writes.
BodyOptions addBodyOptions(CLI::App& cli, FakelolaOptions& o) {
  auto* echoOpt =
      cli.add_flag("--echo", o.echo, "kinematic body that follows the commands (the default)");
  auto* replayOpt =
      cli.add_option("--replay", o.replayPath, "send the sensor frames of this frame log instead");
  replayOpt->excludes(echoOpt);
  auto* simOpt = cli.add_flag(
      "--sim", o.sim, "a MuJoCo physics body (config/physics.yaml) behind the socket, with a ball");
  simOpt->excludes(echoOpt)->excludes(replayOpt);
  auto* ballOpt = cli.add_option("--ball", o.ball, "with --sim: the ball's place x,y in {R}, m")
                      ->capture_default_str()
                      ->needs(simOpt);
  cli.add_option("--scenario", o.scenarioPath,
                 "with --sim: a YAML file with `ball_xy_m: [x, y]` instead of --ball")
      ->needs(simOpt)
      ->excludes(ballOpt);
  cli.add_option("--target", o.target,
                 "with --sim: the kick's target x,y in {R}, m: the outcome says whether the ball "
                 "rolled as far")
      ->needs(simOpt);
  cli.add_option("--push", o.push,
                 "with --sim: FRAME,FX,FY: push the torso with (FX, FY) N, world frame, for 8 "
                 "frames (96 ms) from frame FRAME's start: --push-at FRAME×0.012:FX,FY:0.096")
      ->needs(simOpt);
  cli.add_option("--push-at", o.pushAt,
                 "with --sim: T:FX,FY[:DURATION_S]: push the torso's CoM with (FX, FY) N, world "
                 "frame, for DURATION_S (default 0.1, in whole 1 ms physics steps) from T s; T on "
                 "the frame clock: frame n at n × 12 ms, frame 0 the first client's first frame "
                 "(as --press-chest-at counts and the outcome's fell_at_s reads); |F| ≤ 200 N; "
                 "repeatable, each recorded in the outcome's pushes")
      ->needs(simOpt);
  auto* cameraOpt =
      cli.add_option("--camera-image", o.cameraImage,
                     "with --sim: render the bottom camera's view of the body (synthetic field, "
                     "ball, lens) into this .png every --camera-every frames, for naokick's "
                     "--images")
          ->needs(simOpt);
  cli.add_option("--camera-every", o.cameraEvery, "with --camera-image: frames between images")
      ->check(CLI::Range(1, 1000))
      ->needs(cameraOpt);
  cli.add_option("--outcome", o.outcomePath,
                 "with --sim: write the kick's outcome (ball direction, speed, distance; fall) "
                 "as JSON to this file")
      ->needs(simOpt);
  cli.add_option("--trace", o.tracePath,
                 "with --sim: write one CSV row a frame (torso, ankles, ball, CoM, tilt)")
      ->needs(simOpt);
  auto* afterClientOpt =
      cli.add_option("--after-client-s", o.afterClientS,
                     "with --sim and --exit-on-disconnect: when the client has gone, go on "
                     "simulating this long with its last command held, as LoLA holds it")
          ->check(CLI::Range(0.0, 600.0))
          ->needs(simOpt);
  cli.add_option("--write-model", o.modelPath,
                 "with --sim: write the generated MJCF scene to this file (for MuJoCo's viewer)")
      ->needs(simOpt);
  cli.add_flag("--loop", o.loop, "with --replay: start again at the end instead of stopping")
      ->needs(replayOpt);
  cli.add_option("--press-chest-at", o.chestPresses,
                 "chest button pressed for frames FRAME..FRAME+9 (frames since the first client; "
                 "repeatable)")
      ->excludes(replayOpt);
  cli.add_option("--robot-ids", o.robotIds,
                 "BODY,HEAD: the body and head ids the frames report (RobotConfig), instead of "
                 "the recorded robot's")
      ->excludes(replayOpt);
  return {replayOpt, afterClientOpt};
}

/// The socket, its timing, what is recorded and reported.
void addServerOptions(CLI::App& cli, FakelolaOptions& o, const BodyOptions& body) {
  cli.add_option("--socket", o.server.socketPath, "Unix socket to serve")->capture_default_str();
  cli.add_option("--record", o.server.recordPath,
                 "write every frame sent and received to this frame log");
  cli.add_option("--frames", o.server.maxFrames, "stop after sending this many frames (0: never)");
  auto* exitOpt = cli.add_flag("--exit-on-disconnect", o.server.exitOnDisconnect,
                               "stop when the client goes away");
  body.afterClient->needs(exitOpt);  // without it fakelola waits for the next client instead
  auto* lockstepOpt = cli.add_flag("--lockstep", o.server.lockstep,
                                   "send each frame as soon as the previous one was answered, not "
                                   "every 12 ms (for a simulator stepped once per reply)");
  cli.add_option_function<std::int64_t>(
         "--lockstep-timeout-ms",
         [&o](std::int64_t ms) { o.server.lockstepTimeout = std::chrono::milliseconds(ms); },
         "with --lockstep: send the next frame anyway (a missed cycle) after this long without "
         "a reply (default 1000)")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{3600000}))
      ->needs(lockstepOpt);
  auto* faultsOpt = cli.add_option("--faults", o.faultsPath,
                                   "inject the faults of this file (one KIND@FRAME[:ARG]... a "
                                   "line, see fakelola/README.md \"Faults\")");
  auto* faultOpt =
      cli.add_option("--fault", o.faultSpecs,
                     "inject one fault, e.g. stall@200:3s, nan@300:Position[LHipPitch] "
                     "(repeatable)");
  faultsOpt->excludes(lockstepOpt);
  faultOpt->excludes(lockstepOpt);
  cli.add_option("--report", o.reportPath, "write the report as JSON to this file");
  cli.add_option("--config", o.configDir, "folder with the YAML config files")
      ->capture_default_str();
}

}  // namespace

std::optional<int> parseOptions(int argc, char** argv, FakelolaOptions& o) {
  CLI::App cli{
      "fakelola: a stand-in for the NAO v6's LoLA socket (83 Hz sensor frames over a Unix socket)"};
  o.configDir = config::defaultConfigDir().string();
  const BodyOptions body = addBodyOptions(cli, o);
  addServerOptions(cli, o, body);
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e);
  }
  return std::nullopt;
}

}  // namespace naokick::fakelola

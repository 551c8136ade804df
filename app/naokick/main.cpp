// naokick: the motion module. Connects to LoLA, stays limp until told to stand (chest button
// or --stand), stands up, and sits down again on a second press or SIGINT/SIGTERM before it
// exits. Parse → configure (every file checked; the robot's overrides once LoLA names it) →
// run → report. See docs/naokick.md.

#include <spdlog/spdlog.h>

#include <atomic>
#include <csignal>
#include <fstream>

#include "naokick/app/command_line.hpp"
#include "naokick/app/event_log.hpp"
#include "naokick/app/realtime_setup.hpp"
#include "naokick/app/session.hpp"

namespace {

std::atomic<bool> gStop{false};
extern "C" void onSignal(int) { gStop.store(true); }

std::unique_ptr<naokick::app::Session> configure(const naokick::app::CommandLine& cl,
                                                 const naokick::config::ConfigDir& dir) {
  try {
    return std::make_unique<naokick::app::Session>(cl, dir);
  } catch (const std::exception& e) {
    spdlog::error("configure: {}", e.what());
    return nullptr;
  }
}

/// The motion thread's real-time set-up, logged.
std::vector<naokick::app::RealtimeStep> setUpRealtime(const naokick::app::Session& session) {
  std::vector<naokick::app::RealtimeStep> steps =
      naokick::app::setUpMotionThread(session.config().realtime);
  naokick::app::logSteps(steps);
  return steps;
}

/// LoLA names the robot in its first frame: with override folders for it, configure again.
bool adoptRobot(const naokick::app::CommandLine& cl, const naokick::lola::SensorFrame& first,
                std::unique_ptr<naokick::app::Session>& session,
                std::vector<naokick::app::RealtimeStep>& steps) {
  const naokick::config::RobotIds ids = naokick::app::robotIds(first);
  try {
    const naokick::config::ConfigDir dir = naokick::config::configForRobot(cl.configDir, ids);
    if (dir.overrides().empty()) return true;
    spdlog::info("configure: robot {} / {}: {} override folder(s)", ids.bodyId, ids.headId,
                 dir.overrides().size());
    session = configure(cl, dir);
  } catch (const std::exception& e) {
    spdlog::error("configure: robot {} / {}: {}", ids.bodyId, ids.headId, e.what());
    session.reset();
  }
  if (!session) return false;
  steps = setUpRealtime(*session);  // realtime.yaml may differ for this robot
  session->startVision();
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace naokick;
  app::CommandLine cl;
  if (const auto code = app::parseCommandLine(argc, argv, cl)) return *code;
  app::nameThread("naokick");  // launched through the bundle's loader the name would be ld-linux's

  auto session = configure(cl, config::ConfigDir(cl.configDir));
  if (!session) return 2;
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  std::signal(SIGPIPE, SIG_IGN);  // a closed socket is an error code, not a death

  app::EventLog events;  // before the set-up, so that its thread does not inherit SCHED_FIFO
  std::vector<app::RealtimeStep> steps = setUpRealtime(*session);
  session->startVision();
  lola::Client client(cl.socketPath);
  spdlog::info("naokick: waiting for LoLA at {} (stiffness 0 until {})", cl.socketPath,
               cl.stand ? "connected" : "the chest button is pressed");
  const std::optional<app::FirstFrame> first = app::waitForFirstFrame(client, gStop);
  if (first && !adoptRobot(cl, first->frame, session, steps)) return 2;
  session->run(client, events, gStop, first ? &*first : nullptr, std::move(steps));

  const lola::ClientStats cs = client.stats();
  spdlog::info("{}", session->summaryLine(cs));
  if (!cl.reportPath.empty()) std::ofstream(cl.reportPath) << session->report(cs).dump(2) << "\n";
  return session->exitCode();
}

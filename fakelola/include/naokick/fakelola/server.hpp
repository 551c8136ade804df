#pragma once
// The socket side of fakelola: a Unix stream socket served one client at a time, a sensor
// frame every 12 ms on absolute deadlines while a client is connected (or, with the lockstep
// clock, each frame as soon as the previous one was answered), the client's replies read
// continuously and accounted, and a report when it stops.

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "naokick/fakelola/fault_spec.hpp"
#include "naokick/fakelola/report.hpp"
#include "naokick/fakelola/sensor_source.hpp"
#include "naokick/model/joint_limits.hpp"

namespace naokick::fakelola {

struct ServerOptions {
  std::string socketPath = "/tmp/robocup";
  std::uint64_t maxFrames = 0;    // stop after this many frames; 0: no limit
  bool exitOnDisconnect = false;  // stop when the connected client goes away
  std::string recordPath;         // frame log of everything sent and received; empty: none
  std::string mode = "echo";      // for the report
  // Lockstep clock (for a simulator stepped one 12 ms frame per reply): the next frame goes
  // out as soon as the previous one has had its first reply, valid or not, instead of at the
  // next 12 ms deadline. Without a reply within lockstepTimeout it goes out anyway and that
  // cycle counts as missed. SensorSource::nextFrame(n + 1) is called only after the reply to
  // frame n was processed (SensorSource::command() for a valid one) or timed out.
  bool lockstep = false;
  std::chrono::milliseconds lockstepTimeout{1000};
  // Faults to inject (fault_spec.hpp), realtime clock only: frames edited, dropped, bunched or
  // cut, the server stalling or not reading. Frame numbers count frames made by the source.
  std::vector<Fault> faults;
};

class Server {
 public:
  /// Binds the socket (removing a stale socket file first). Throws std::runtime_error naming
  /// the path on failure.
  Server(ServerOptions options, SensorSource& source, const model::JointLimits& limits);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  /// Serves until a stop condition (frames, disconnect, SIGINT/SIGTERM, replay end).
  Report run();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace naokick::fakelola

#pragma once
// naokick-tool jitter and experiment: the programs they run (fakelola, naokick, cyclictest,
// stress-ng) as child processes with their output in files. posix_spawn, so nothing runs
// between fork and exec.

#include <sys/types.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace naokick::tool {

/// A program could not be started (not found, not executable).
class StartError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ChildProcess {
 public:
  /// Starts argv[0] (searched on PATH when it has no '/') with stdout and stderr into these
  /// files (truncated). Throws StartError.
  ChildProcess(const std::vector<std::string>& argv, const std::string& stdoutPath,
               const std::string& stderrPath);
  /// A child still running is killed (SIGKILL) and reaped: no orphan outlives the tool.
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  /// Exit code once it has ended within `timeout` (128 + signal if killed), else nullopt.
  std::optional<int> waitFor(std::chrono::milliseconds timeout);
  /// Sends `sig` if it is still running.
  void signal(int sig);
  /// SIGTERM, then SIGKILL after `grace`; returns the exit code.
  int stop(int sig, std::chrono::milliseconds grace);
  /// Reaps it if it has ended: a child that died is not running (a zombie is not).
  bool running() { return !reap(false); }
  const std::string& name() const { return name_; }

 private:
  std::optional<int> reap(bool block);
  pid_t pid_ = -1;
  std::string name_;
  std::optional<int> exitCode_;
};

/// Waits until `socket` exists as a socket, while `server` runs, at most `timeout`.
/// Returns at once when the server has died.
bool waitForSocket(const std::string& socket, ChildProcess& server,
                   std::chrono::milliseconds timeout);

/// A JSON file, or null when it is missing or not JSON (a child that died before writing it).
nlohmann::json readJsonOrNull(const std::string& path);

/// The full path of `program` on PATH, or nullopt.
std::optional<std::string> findOnPath(const std::string& program);

/// Runs argv to completion (at most `timeout`), its stdout and stderr into `outputPath`;
/// returns the exit code, or nullopt when it did not start or did not end in time.
std::optional<int> runToEnd(const std::vector<std::string>& argv, const std::string& outputPath,
                            std::chrono::milliseconds timeout);

}  // namespace naokick::tool

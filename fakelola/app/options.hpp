#pragma once
// fakelola's command line: which body, which socket, what to record and report.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "naokick/fakelola/server.hpp"

namespace naokick::fakelola {

struct FakelolaOptions {
  ServerOptions server;
  std::string configDir;
  std::string replayPath;  // --replay: the frames of this log
  bool echo = false;       // --echo: the default body, said out loud
  bool sim = false;        // --sim: the MuJoCo body; neither: the echo body
  bool loop = false;       // --replay: start again at the end
  std::vector<std::uint64_t> chestPresses;
  std::string ball = "0.15,-0.05";  // --sim: the ball's place in {R}
  std::string scenarioPath;         // ... or from this file's ball_xy_m
  std::string target;               // --sim: the kick's target x,y in {R}, for the outcome
  std::string outcomePath;
  std::string modelPath;
  std::string tracePath;
  double afterClientS = 0.0;
  std::string reportPath;
  std::string robotIds;    // "BODY,HEAD": the ids the frames report instead of the fixture's
  std::string faultsPath;  // --faults: one fault spec a line
  std::vector<std::string> faultSpecs;  // --fault: one each
  std::string push;  // --sim: "FRAME,FX,FY": push the torso (N) for 8 frames from FRAME
  std::vector<std::string> pushAt;  // --sim: "T:FX,FY[:DURATION_S]" each (physics/push.hpp)
  std::string cameraImage;          // --sim: the bottom camera's view, written to this .png
  int cameraEvery = 8;              // … every this many frames
};

/// Reads argv. Returns the code to exit with (0 after --help, non-zero for a bad command line,
/// with the reason printed), or nothing to go on.
std::optional<int> parseOptions(int argc, char** argv, FakelolaOptions& out);

}  // namespace naokick::fakelola

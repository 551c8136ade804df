#pragma once
// What fakelola says when it stops: a few lines for people and a JSON file for tests.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "naokick/fakelola/fault_spec.hpp"
#include "naokick/fakelola/reply_accounting.hpp"
#include "naokick/fakelola/summary.hpp"
#include "naokick/lola/joints.hpp"

namespace naokick::fakelola {

struct Report {
  std::string mode;        // "echo" or "replay"
  std::string stopReason;  // "frames", "client_disconnected", "signal", "replay_end"
  // "realtime" (a frame every 12 ms) or "lockstep" (a frame per reply; then sendJitterUs,
  // sendJitterHistogram and deadlinesSkipped are empty: there are no deadlines to be late for)
  std::string clock = "realtime";
  ReplyCounts replies;
  Summary latencyUs;
  Summary sendJitterUs;
  std::vector<HistogramBin> latencyHistogram;     // 1 µs bins, for the jitter suite's plots
  std::vector<HistogramBin> sendJitterHistogram;  // 1 µs bins
  std::uint64_t clientsConnected = 0;
  std::uint64_t sendsSkipped =
      0;  // deadlines with the previous frame still unsent (client not reading)
  std::uint64_t deadlinesSkipped = 0;  // deadlines passed over because fakelola itself ran late
  std::uint64_t recordDropped = 0;     // frames the --record log had no room for
  lola::JointArray<float> finalMeasuredPosition;
  lola::JointArray<float> finalCommandedStiffness;
  std::vector<FaultRecord> faultsInjected;  // the faults that acted, in the order given
};

/// Builds the report's timing part from the accounting.
Report makeReport(const ReplyAccounting& accounting);

nlohmann::json toJson(const Report& report);
std::string toText(const Report& report);

}  // namespace naokick::fakelola

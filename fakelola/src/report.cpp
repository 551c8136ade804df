#include "naokick/fakelola/report.hpp"

#include <fmt/format.h>

namespace naokick::fakelola {
namespace {

nlohmann::json summaryJson(const Summary& s) {
  return {{"p50", s.p50}, {"p99", s.p99},   {"p999", s.p999},
          {"max", s.max}, {"mean", s.mean}, {"count", s.count}};
}

// {"bin_us": 1, "bins": [[lower, count], ...]}: only the bins that hold a sample.
nlohmann::json histogramJson(const std::vector<HistogramBin>& bins) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& b : bins) list.push_back({b.lower, b.count});
  return {{"bin_us", 1}, {"bins", list}};
}

nlohmann::json faultsJson(const std::vector<FaultRecord>& faults) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& f : faults) {
    list.push_back({{"spec", f.spec}, {"kind", f.kind}, {"frame", f.frame}, {"frames", f.frames}});
  }
  return list;
}

}  // namespace

Report makeReport(const ReplyAccounting& accounting) {
  Report r;
  r.replies = accounting.counts();
  r.latencyUs = summarize(accounting.latenciesUs());
  r.sendJitterUs = summarize(accounting.sendJitterUs());
  r.latencyHistogram = histogram(accounting.latenciesUs());
  r.sendJitterHistogram = histogram(accounting.sendJitterUs());
  return r;
}

nlohmann::json toJson(const Report& r) {
  nlohmann::json invalid = nlohmann::json::object();
  for (std::size_t i = 1; i < kReplyOutcomeCount; ++i) {  // 0 is Valid
    invalid[std::string(outcomeName(static_cast<ReplyOutcome>(i)))] = r.replies.byOutcome[i];
  }
  invalid["extra_replies"] = r.replies.extraReplies;
  return {
      {"mode", r.mode},
      {"stop_reason", r.stopReason},
      {"clock", r.clock},
      {"frames_sent", r.replies.framesSent},
      {"replies_valid", r.replies.repliesValid},
      {"latency_us", summaryJson(r.latencyUs)},
      {"missed_cycles", r.replies.missedCycles},
      {"invalid_replies", invalid},
      {"send_jitter_us", summaryJson(r.sendJitterUs)},
      {"latency_histogram_us", histogramJson(r.latencyHistogram)},
      {"send_jitter_histogram_us", histogramJson(r.sendJitterHistogram)},
      {"clients_connected", r.clientsConnected},
      {"sends_skipped", r.sendsSkipped},
      {"deadlines_skipped", r.deadlinesSkipped},
      {"record_dropped", r.recordDropped},
      {"final_measured_position", r.finalMeasuredPosition.values},
      {"final_commanded_stiffness", r.finalCommandedStiffness.values},
      {"faults_injected", faultsJson(r.faultsInjected)},
  };
}

std::string toText(const Report& r) {
  std::string invalid;
  for (std::size_t i = 1; i < kReplyOutcomeCount; ++i) {
    if (r.replies.byOutcome[i] == 0) continue;
    invalid +=
        fmt::format(" {}={}", outcomeName(static_cast<ReplyOutcome>(i)), r.replies.byOutcome[i]);
  }
  if (r.replies.extraReplies > 0)
    invalid += fmt::format(" extra_replies={}", r.replies.extraReplies);
  if (invalid.empty()) invalid = " none";
  std::string s;
  const bool lockstep = r.clock == "lockstep";
  s += fmt::format("fakelola ({}, {} clock) stopped: {}\n", r.mode, r.clock, r.stopReason);
  s += fmt::format("  frames sent {}, clients {}, valid replies {}, missed cycles {}\n",
                   r.replies.framesSent, r.clientsConnected, r.replies.repliesValid,
                   r.replies.missedCycles);
  s += fmt::format("  invalid:{}\n", invalid);
  s += fmt::format(
      "  reply latency us: p50 {:.0f}, p99 {:.0f}, p99.9 {:.0f}, max {:.0f}, mean {:.0f} ({} "
      "replies)\n",
      r.latencyUs.p50, r.latencyUs.p99, r.latencyUs.p999, r.latencyUs.max, r.latencyUs.mean,
      r.latencyUs.count);
  if (!lockstep) {  // lockstep has no deadlines to be late for
    s += fmt::format("  send jitter us:   p50 {:.0f}, p99 {:.0f}, p99.9 {:.0f}, max {:.0f}\n",
                     r.sendJitterUs.p50, r.sendJitterUs.p99, r.sendJitterUs.p999,
                     r.sendJitterUs.max);
  }
  if (r.sendsSkipped + r.deadlinesSkipped + r.recordDropped > 0) {
    if (lockstep) {
      s += fmt::format("  sends skipped (client not reading) {}, record dropped {}\n",
                       r.sendsSkipped, r.recordDropped);
    } else {
      s += fmt::format(
          "  sends skipped (client not reading) {}, deadlines skipped (fakelola late) {}, "
          "record dropped {}\n",
          r.sendsSkipped, r.deadlinesSkipped, r.recordDropped);
    }
  }
  for (const auto& f : r.faultsInjected)
    s += fmt::format("  fault {} at frame {} ({} frames)\n", f.spec, f.frame, f.frames);
  return s;
}

}  // namespace naokick::fakelola

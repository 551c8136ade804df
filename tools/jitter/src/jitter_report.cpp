#include "naokick/jitter/jitter_report.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <sys/utsname.h>

#include <fstream>

namespace naokick::tool {
namespace {

nlohmann::json percentiles(const nlohmann::json& summary) {
  nlohmann::json j;
  for (const char* k : {"p50", "p99", "p999", "max", "mean", "count"})
    if (summary.contains(k)) j[k] = summary[k];
  return j;
}

std::string commandLine(const std::vector<std::string>& argv) {
  return fmt::format("{}", fmt::join(argv, " "));
}

// naokick's "realtime" steps as "step ok (detail)", whatever else it holds as JSON.
std::string naokickRealtime(const nlohmann::json& rt) {
  if (!rt["naokick_has_realtime_flags"].get<bool>())
    return "SCHED_OTHER, whole process pinned (no --realtime-priority in this naokick)";
  const auto& steps = rt["naokick"];
  if (steps.is_null()) return "flags passed, no \"realtime\" in its report";
  if (!steps.is_array()) return steps.dump();
  std::string s;
  for (const auto& step : steps) {
    if (!s.empty()) s += ", ";
    s += fmt::format("{} {}", step.value("step", std::string("?")),
                     step.value("ok", false) ? "ok" : "FAILED");
    if (!step.value("ok", false)) s += " (" + step.value("detail", std::string()) + ")";
  }
  return s;
}

double num(const nlohmann::json& j, const char* key) {
  return j.contains(key) && j[key].is_number() ? j[key].get<double>() : 0.0;
}

}  // namespace

nlohmann::json machineJson() {
  utsname u{};
  uname(&u);
  std::string rt;
  std::ifstream("/sys/kernel/realtime") >> rt;
  const std::string version = u.version;
  return {{"kernel", u.release},
          {"kernel_version", version},
          {"preempt_rt", rt == "1" || version.find("PREEMPT_RT") != std::string::npos},
          {"cpus", allowedCpus().size()}};
}

nlohmann::json jitterJson(const JitterInputs& in) {
  const JitterRun& run = *in.run;
  const nlohmann::json& f = in.fakelola;
  const auto framesSent = f.value("frames_sent", std::uint64_t{0});
  const auto missed = f.value("missed_cycles", std::uint64_t{0});
  const double fraction =
      framesSent == 0 ? 1.0 : static_cast<double>(missed) / static_cast<double>(framesSent);
  nlohmann::json j = {
      {"name", in.name},
      {"frames", in.framesRequested},
      {"frames_sent", framesSent},
      {"replies_valid", f.value("replies_valid", std::uint64_t{0})},
      {"load", loadName(in.load)},
      {"load_command", commandLine(run.loadCommand)},
      {"cpu", in.cpu},
      {"priority", in.priority},
      {"duration_s", run.durationS},
      {"machine", machineJson()},
      {"reply_latency_us", percentiles(f.value("latency_us", nlohmann::json::object()))},
      {"missed_cycles", missed},
      {"missed_fraction", fraction},
      {"max_missed_fraction", in.maxMissedFraction},
      {"passed", fraction <= in.maxMissedFraction && run.naokickExit == 0},
      {"send_jitter_us", percentiles(f.value("send_jitter_us", nlohmann::json::object()))},
      {"invalid_replies", f.value("invalid_replies", nlohmann::json::object())},
      {"deadlines_skipped", f.value("deadlines_skipped", 0)},
      {"commands",
       {{"fakelola", commandLine(run.fakelolaCommand)},
        {"naokick", commandLine(run.naokickCommand)},
        {"cyclictest", commandLine(run.cyclictestCommand)}}},
      {"exit_codes",
       {{"naokick", run.naokickExit},
        {"fakelola", run.fakelolaExit},
        {"cyclictest", run.cyclictestExit}}},
      {"warnings", run.warnings},
  };
  // The set-up as asked for, and (once naokick reports it) what naokick says worked.
  nlohmann::json rt = {
      {"fifo_permitted", run.fifoPermitted},
      {"fakelola", run.fifoPermitted
                       ? fmt::format("SCHED_FIFO {} on CPU {} (chrt, taskset)", in.priority, in.cpu)
                       : fmt::format("SCHED_OTHER on CPU {} (taskset)", in.cpu)},
      {"naokick_has_realtime_flags", run.naokickHasRealtimeFlags},
      {"naokick", nullptr}};
  nlohmann::json nk = {{"tick_us", nullptr}, {"overruns", nullptr}, {"exit", nullptr}};
  if (in.naokick.is_object()) {
    if (in.naokick.contains("realtime")) rt["naokick"] = in.naokick["realtime"];
    if (in.naokick.contains("tick_us")) nk["tick_us"] = in.naokick["tick_us"];
    if (in.naokick.contains("overruns")) nk["overruns"] = in.naokick["overruns"];
    if (in.naokick.contains("exit")) nk["exit"] = in.naokick["exit"];
  }
  j["machine"]["load_average_before"] = run.loadAverageBefore;
  j["machine"]["load_average_after"] = run.loadAverageAfter;
  j["realtime"] = rt;
  j["naokick"] = nk;
  j["cyclictest"] = nullptr;
  j["reply_p99_minus_cyclictest_p99_us"] = nullptr;
  if (in.cyclictest) {
    const LatencyDistribution& c = *in.cyclictest;
    j["cyclictest"] = {{"interval_us", in.cyclictestIntervalUs},
                       {"policy", run.fifoPermitted ? "SCHED_FIFO" : "SCHED_OTHER"},
                       {"priority", run.fifoPermitted ? in.priority : 0},
                       {"cpu", in.cpu},
                       {"count", c.count()},
                       {"overflow", c.overflow},
                       {"min", c.minUs},
                       {"p50", c.percentile(0.5)},
                       {"p99", c.percentile(0.99)},
                       {"p999", c.percentile(0.999)},
                       {"max", c.maxUs},
                       {"avg", c.meanUs}};
    j["reply_p99_minus_cyclictest_p99_us"] = num(j["reply_latency_us"], "p99") - c.percentile(0.99);
  }
  return j;
}

std::string jitterSummary(const nlohmann::json& j) {
  std::string s;
  const auto& m = j["machine"];
  s += fmt::format("jitter '{}': {} frames sent in {:.1f} s, load {}, CPU {}, priority {}\n",
                   j["name"].get<std::string>(), j["frames_sent"].get<std::uint64_t>(),
                   j["duration_s"].get<double>(), j["load"].get<std::string>(), j["cpu"].get<int>(),
                   j["priority"].get<int>());
  s += fmt::format("  machine: Linux {}{}, {} CPUs, load average {} before, {} after\n",
                   m["kernel"].get<std::string>(),
                   m["preempt_rt"].get<bool>() ? " PREEMPT_RT" : " (no PREEMPT_RT)",
                   m["cpus"].get<std::size_t>(), m.value("load_average_before", std::string()),
                   m.value("load_average_after", std::string()));
  const auto& r = j["reply_latency_us"];
  s += fmt::format(
      "  reply latency us:    p50 {:.0f}  p99 {:.0f}  p99.9 {:.0f}  max {:.0f}  mean "
      "{:.1f}\n",
      num(r, "p50"), num(r, "p99"), num(r, "p999"), num(r, "max"), num(r, "mean"));
  const auto& sj = j["send_jitter_us"];
  s += fmt::format("  fakelola send late:  p50 {:.0f}  p99 {:.0f}  p99.9 {:.0f}  max {:.0f}\n",
                   num(sj, "p50"), num(sj, "p99"), num(sj, "p999"), num(sj, "max"));
  if (!j["cyclictest"].is_null()) {
    const auto& c = j["cyclictest"];
    s += fmt::format(
        "  cyclictest us:       p50 {:.0f}  p99 {:.0f}  p99.9 {:.0f}  max {:.0f}  avg {:.1f}  "
        "({} wake-ups, {} policy)\n",
        num(c, "p50"), num(c, "p99"), num(c, "p999"), num(c, "max"), num(c, "avg"),
        c["count"].get<std::uint64_t>(), c["policy"].get<std::string>());
    s += fmt::format("  reply p99 - cyclictest p99: {:.0f} us\n",
                     j["reply_p99_minus_cyclictest_p99_us"].get<double>());
  }
  const auto& nk = j["naokick"];
  if (nk["tick_us"].is_object())
    s += fmt::format("  naokick tick us:     p50 {:.0f}  p99 {:.0f}  max {:.0f}\n",
                     num(nk["tick_us"], "p50"), num(nk["tick_us"], "p99"),
                     num(nk["tick_us"], "max"));
  if (nk["overruns"].is_object())
    s += fmt::format("  naokick overruns:    {} (budget {:.0f} us, worst {:.0f} us)\n",
                     nk["overruns"].value("count", 0), num(nk["overruns"], "budget_us"),
                     num(nk["overruns"], "worst_us"));
  const auto& rt = j["realtime"];
  s += fmt::format("  realtime: fakelola {}; naokick {}\n", rt["fakelola"].get<std::string>(),
                   naokickRealtime(rt));
  for (const auto& w : j["warnings"]) s += "  warning: " + w.get<std::string>() + "\n";
  s += fmt::format("  missed cycles {} of {} ({:.4f} %, limit {:.4f} %): {}\n",
                   j["missed_cycles"].get<std::uint64_t>(), j["frames_sent"].get<std::uint64_t>(),
                   100.0 * j["missed_fraction"].get<double>(),
                   100.0 * j["max_missed_fraction"].get<double>(),
                   j["passed"].get<bool>() ? "PASS" : "FAIL");
  return s;
}

}  // namespace naokick::tool

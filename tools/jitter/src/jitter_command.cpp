#include "naokick/jitter/jitter_command.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "naokick/jitter/jitter_cyclictest.hpp"
#include "naokick/jitter/jitter_plot.hpp"
#include "naokick/jitter/jitter_report.hpp"
#include "naokick/jitter/jitter_run.hpp"
#include "naokick/tool/child_process.hpp"
#include "naokick/tool/number_list.hpp"

namespace naokick::tool {
namespace {

namespace fs = std::filesystem;

constexpr double kDeadlineUs = 12000.0;

struct JitterOptions {
  std::uint64_t frames = 10000;
  std::string load = "none";
  std::string out;
  std::string name;
  std::string bin;
  int priority = 40;  // realtime.motion_priority in config/motion.yaml
  int cpu = 0;
  int cyclictestIntervalUs = 1000;
  bool noCyclictest = false;
  double maxMissedFraction = 0.001;
  bool json = false;
};

int runJitterCommand(const JitterOptions& o) {
  if (!(o.maxMissedFraction >= 0.0 && o.maxMissedFraction <= 1.0))
    throw UsageError("--max-missed-fraction: 0 … 1");
  if (o.cyclictestIntervalUs < 100) throw UsageError("--cyclictest-interval: at least 100 us");
  JitterRunOptions r;
  r.frames = o.frames;
  r.load = parseLoad(o.load);
  const std::string name = o.name.empty() ? std::string(loadName(r.load)) : o.name;
  r.outDir = o.out.empty() ? (fs::path("build") / "jitter" / name).string() : o.out;
  r.binDir = o.bin.empty() ? fs::read_symlink("/proc/self/exe").parent_path().string() : o.bin;
  r.priority = o.priority;
  r.cpu = o.cpu;
  r.cyclictest = !o.noCyclictest;
  r.cyclictestIntervalUs = o.cyclictestIntervalUs;

  JitterRun run;
  try {
    run = runJitter(r);
  } catch (const StartError& e) {
    throw UsageError(e.what());
  }
  for (const auto& w : run.warnings) std::cerr << "naokick-tool jitter: warning: " << w << "\n";

  JitterInputs in;
  in.name = name;
  in.framesRequested = o.frames;
  in.load = r.load;
  in.priority = o.priority;
  in.cpu = o.cpu;
  in.cyclictestIntervalUs = o.cyclictestIntervalUs;
  in.maxMissedFraction = o.maxMissedFraction;
  in.run = &run;
  in.fakelola = readJsonOrNull(run.fakelolaReport);
  if (!in.fakelola.is_object())
    throw std::runtime_error(
        fmt::format("no fakelola report '{}' (fakelola exit {}): see fakelola.txt in {}",
                    run.fakelolaReport, run.fakelolaExit, r.outDir));
  in.naokick = readJsonOrNull(run.naokickReport);
  if (r.cyclictest && !run.cyclictestResult.empty()) {
    const nlohmann::json c = readJsonOrNull(run.cyclictestResult);
    if (c.is_object()) {
      in.cyclictest = fromCyclictestJson(c);
    } else {
      run.warnings.push_back(
          fmt::format("no cyclictest result (exit {}): see cyclictest.txt", run.cyclictestExit));
    }
  }
  if (run.naokickExit != 0)
    run.warnings.push_back(fmt::format("naokick exited {}: see naokick.txt", run.naokickExit));

  nlohmann::json j = jitterJson(in);
  const fs::path out(r.outDir);
  std::vector<PlotSeries> series;
  if (in.fakelola.contains("latency_histogram_us")) {
    series.push_back({"reply latency (fakelola: sensor frame sent -> reply read)",
                      fromFakelolaHistogram(in.fakelola["latency_histogram_us"])});
    series.push_back({"fakelola send lateness (its own wake-up)",
                      fromFakelolaHistogram(in.fakelola["send_jitter_histogram_us"])});
  }
  if (in.cyclictest) series.push_back({"cyclictest wake-up latency", *in.cyclictest});
  const std::string png = (out / "jitter.png").string();
  writeJitterPlot(series, png,
                  fmt::format("naokick jitter '{}': {} frames, load {}", name,
                              j["frames_sent"].get<std::uint64_t>(), loadName(r.load)),
                  kDeadlineUs);
  j["files"] = {{"json", (out / "jitter.json").string()}, {"png", png}};
  std::ofstream(out / "jitter.json") << j.dump(2) << "\n";
  if (o.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << jitterSummary(j) << "  wrote " << (out / "jitter.json").string() << " and " << png
              << "\n";
  }
  return j["passed"].get<bool>() ? 0 : 1;
}

}  // namespace

void addJitterCommand(CLI::App& app, std::function<int()>& run) {
  auto o = std::make_shared<JitterOptions>();
  auto* cmd = app.add_subcommand(
      "jitter",
      "run fakelola --echo and naokick --stand against each other for N frames (idle or under "
      "stress-ng load) beside cyclictest; write jitter.json and jitter.png; exit 1 when too "
      "many 12 ms cycles are missed");
  cmd->add_option("--frames", o->frames, "frames naokick answers before it sits down")
      ->capture_default_str();
  cmd->add_option("--load", o->load,
                  "none; other-core: stress-ng on every CPU but --cpu; all: on every CPU")
      ->capture_default_str();
  cmd->add_option("--out", o->out, "output folder (default build/jitter/NAME)");
  cmd->add_option("--name", o->name, "name of the run (default: the load)");
  cmd->add_option("--priority", o->priority,
                  "SCHED_FIFO priority of naokick's motion thread, fakelola and cyclictest")
      ->capture_default_str();
  cmd->add_option("--cpu", o->cpu, "CPU of the motion thread, fakelola and cyclictest")
      ->capture_default_str();
  cmd->add_option("--cyclictest-interval", o->cyclictestIntervalUs,
                  "cyclictest's wake-up period in us")
      ->capture_default_str();
  cmd->add_flag("--no-cyclictest", o->noCyclictest, "skip the cyclictest floor");
  cmd->add_option("--bin", o->bin,
                  "folder with fakelola and naokick (default: naokick-tool's own folder)");
  cmd->add_option("--max-missed-fraction", o->maxMissedFraction,
                  "fail (exit 1) above this fraction of missed cycles")
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "print jitter.json instead of the summary");
  cmd->callback([&run, o] { run = [o] { return runJitterCommand(*o); }; });
}

}  // namespace naokick::tool

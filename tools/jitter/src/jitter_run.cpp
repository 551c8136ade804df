#include "naokick/jitter/jitter_run.hpp"

#include <fmt/format.h>
#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <thread>

#include "naokick/jitter/jitter_cyclictest.hpp"
#include "naokick/lola/cycle.hpp"
#include "naokick/tool/child_process.hpp"
#include "naokick/tool/number_list.hpp"

namespace naokick::tool {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

constexpr std::uint64_t kFrameMargin = 2000;  // the sit-down after --max-frames, and slack
using lola::kCycleS;

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void requireProgram(const std::string& program, const std::string& why) {
  if (!findOnPath(program))
    throw UsageError(fmt::format("'{}' not found on PATH: {}", program, why));
}

std::vector<std::string> concat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// Whether this process may make a thread SCHED_FIFO at `priority`: tried on a thread of its
// own that ends at once (the children inherit the same limits and capabilities).
bool fifoPermitted(int priority) {
  int err = 0;
  std::thread probe([&] {
    sched_param p{};
    p.sched_priority = priority;
    err = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p);
  });
  probe.join();
  return err == 0;
}

}  // namespace

std::string loadAverage() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  if (!(in >> a >> b >> c)) return "";
  return a + " " + b + " " + c;
}

std::vector<int> allowedCpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  std::vector<int> cpus;
  if (sched_getaffinity(0, sizeof(set), &set) != 0) return {0};
  for (int c = 0; c < CPU_SETSIZE; ++c)
    if (CPU_ISSET(c, &set)) cpus.push_back(c);
  return cpus;
}

namespace {

void checkOptions(const JitterRunOptions& o, const std::vector<int>& cpus) {
  if (std::find(cpus.begin(), cpus.end(), o.cpu) == cpus.end())
    throw UsageError(fmt::format("--cpu {}: not among the CPUs this process may use", o.cpu));
  if (o.priority < 1 || o.priority > 99) throw UsageError("--priority: 1 … 99 (SCHED_FIFO)");
  if (o.frames == 0) throw UsageError("--frames: at least 1");
  const fs::path bin(o.binDir);
  for (const char* program : {"fakelola", "naokick"}) {
    if (!fs::exists(bin / program))
      throw UsageError(fmt::format("no '{}' in --bin '{}'", program, o.binDir));
  }
  if (o.load != Load::None)
    requireProgram("stress-ng", "--load needs it (Debian package stress-ng; scripts/setup)");
  if (o.cyclictest)
    requireProgram("cyclictest",
                   "the wake-up floor needs it (Debian package rt-tests; scripts/setup), or pass "
                   "--no-cyclictest");
  requireProgram("taskset", "it pins fakelola to --cpu (Debian package util-linux)");
}

// Sets run.fifoPermitted: SCHED_FIFO allowed and chrt there to ask for it.
void checkFifo(const JitterRunOptions& o, JitterRun& run) {
  run.fifoPermitted = fifoPermitted(o.priority);
  if (!run.fifoPermitted) {
    run.warnings.push_back(fmt::format(
        "SCHED_FIFO {} refused (not root, no CAP_SYS_NICE or RLIMIT_RTPRIO): fakelola runs at "
        "SCHED_OTHER{}",
        o.priority, o.cyclictest ? ", cyclictest (which needs it) is skipped" : ""));
  } else if (!findOnPath("chrt")) {
    run.fifoPermitted = false;
    run.warnings.push_back("no chrt (util-linux): fakelola runs at SCHED_OTHER");
  }
}

// Sets run.naokickHasRealtimeFlags from what `naokick --help` lists.
void checkNaokickFlags(const fs::path& bin, const fs::path& out, JitterRun& run) {
  const std::string help = (out / "naokick-help.txt").string();
  runToEnd({(bin / "naokick").string(), "--help"}, help, 10s);
  const std::string helpText = readFile(help);
  run.naokickHasRealtimeFlags = helpText.find("--realtime-priority") != std::string::npos &&
                                helpText.find("--cpu") != std::string::npos;
  if (!run.naokickHasRealtimeFlags)
    run.warnings.push_back(
        "naokick has no --realtime-priority/--cpu yet: it runs at SCHED_OTHER, the whole "
        "process pinned to --cpu with taskset");
}

// stress-ng on the other CPUs, or nothing without --load.
std::unique_ptr<ChildProcess> startLoad(const JitterRunOptions& o, const std::vector<int>& cpus,
                                        int boundS, const fs::path& out, JitterRun& run) {
  run.loadCommand = stressCommand(o.load, o.cpu, cpus, boundS);
  if (run.loadCommand.empty()) return nullptr;
  auto load = std::make_unique<ChildProcess>(run.loadCommand, (out / "stress-ng.txt").string(),
                                             (out / "stress-ng.txt").string());
  std::this_thread::sleep_for(1s);  // workers up before the first frame
  if (!load->running()) throw std::runtime_error("stress-ng ended at once: see stress-ng.txt");
  return load;
}

// cyclictest's wake-up floor on --cpu, or nothing without it or without SCHED_FIFO.
std::unique_ptr<ChildProcess> startCyclictest(const JitterRunOptions& o, int boundS,
                                              const fs::path& out, JitterRun& run) {
  if (!o.cyclictest || !run.fifoPermitted) return nullptr;
  CyclictestOptions c;
  c.priority = o.priority;
  c.cpu = o.cpu;
  c.intervalUs = o.cyclictestIntervalUs;
  c.durationS = boundS;
  c.jsonPath = (out / "cyclictest.json").string();
  std::error_code ec;
  fs::remove(c.jsonPath, ec);
  run.cyclictestCommand = cyclictestCommand(c);
  run.cyclictestResult = c.jsonPath;
  return std::make_unique<ChildProcess>(run.cyclictestCommand, (out / "cyclictest.txt").string(),
                                        (out / "cyclictest.txt").string());
}

std::vector<std::string> naokickCommand(const JitterRunOptions& o, const fs::path& bin,
                                        const fs::path& socket, const std::vector<std::string>& pin,
                                        const JitterRun& run) {
  std::vector<std::string> naokick{
      (bin / "naokick").string(), "--lola",   socket.string(),  "--stand", "--max-frames",
      std::to_string(o.frames),   "--report", run.naokickReport};
  if (run.naokickHasRealtimeFlags) {
    naokick.insert(naokick.end(), {"--realtime-priority", std::to_string(o.priority), "--cpu",
                                   std::to_string(o.cpu)});
  } else {
    naokick = concat(pin, naokick);
  }
  return naokick;
}

// Runs naokick to its end (or its time limit) and sets its exit code and duration.
void runNaokick(int boundS, const fs::path& out, JitterRun& run) {
  const auto started = std::chrono::steady_clock::now();
  {
    ChildProcess motion(run.naokickCommand, (out / "naokick.txt").string(),
                        (out / "naokick.txt").string());
    const auto code = motion.waitFor(std::chrono::seconds(boundS));
    run.naokickExit = code ? *code : motion.stop(SIGTERM, 5s);
  }
  run.durationS = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
}

}  // namespace

JitterRun runJitter(const JitterRunOptions& o) {
  const std::vector<int> cpus = allowedCpus();
  checkOptions(o, cpus);
  const fs::path bin(o.binDir);
  const fs::path out(o.outDir);
  fs::create_directories(out);
  JitterRun run;
  run.loadAverageBefore = loadAverage();
  checkFifo(o, run);
  checkNaokickFlags(bin, out, run);

  const double loopS = static_cast<double>(o.frames) * kCycleS;
  const int boundS = static_cast<int>(loopS * 1.5) + 120;  // the programs' own time limits
  const fs::path socket = out / "lola.sock";
  std::error_code ec;
  fs::remove(socket, ec);
  const std::unique_ptr<ChildProcess> load = startLoad(o, cpus, boundS, out, run);
  const std::unique_ptr<ChildProcess> floor = startCyclictest(o, boundS, out, run);

  const std::vector<std::string> pin{"taskset", "-c", std::to_string(o.cpu)};
  const std::vector<std::string> fifo =
      run.fifoPermitted ? std::vector<std::string>{"chrt", "-f", std::to_string(o.priority)}
                        : std::vector<std::string>{};
  run.fakelolaReport = (out / "fakelola.json").string();
  run.naokickReport = (out / "naokick.json").string();
  fs::remove(run.fakelolaReport, ec);
  fs::remove(run.naokickReport, ec);
  run.fakelolaCommand = concat(
      concat(fifo, pin),
      {(bin / "fakelola").string(), "--echo", "--socket", socket.string(), "--exit-on-disconnect",
       "--frames", std::to_string(o.frames + kFrameMargin), "--report", run.fakelolaReport});
  ChildProcess fakelola(run.fakelolaCommand, (out / "fakelola.txt").string(),
                        (out / "fakelola.txt").string());
  if (!waitForSocket(socket.string(), fakelola, 10s))
    throw std::runtime_error("fakelola did not open its socket: see fakelola.txt");

  run.naokickCommand = naokickCommand(o, bin, socket, pin, run);
  runNaokick(boundS, out, run);
  const auto fakelolaCode = fakelola.waitFor(15s);
  run.fakelolaExit = fakelolaCode ? *fakelolaCode : fakelola.stop(SIGTERM, 5s);
  if (floor) run.cyclictestExit = floor->stop(SIGINT, 10s);  // SIGINT: it writes its result
  if (load) load->stop(SIGINT, 15s);
  run.loadAverageAfter = loadAverage();
  return run;
}

}  // namespace naokick::tool

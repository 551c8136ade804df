// SIGINT/SIGTERM end naokick within a bounded time whatever LoLA does (docs/naokick.md, "The
// lifecycle"): about 1 s once no reply goes out, at most the sit, the release and 1 s.

#include <gtest/gtest.h>

#include <csignal>

#include "../unit/fixtures.hpp"
#include "../unit/lola_peer.hpp"
#include "loop_run.hpp"
#include "naokick/lola/encode.hpp"

namespace naokick::test {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

struct StopRun {
  std::optional<int> exitCode;
  Clock::duration signalToExit{};
  nlohmann::json report;
  std::string log;
};

/// The real sitting frame with the torso upright: the peer never moves, so a frame leaning 57°
/// (a NAO sitting) would be a fall once naokick stands — and a flood stands it up in < 1 s.
std::vector<char> uprightSittingFrame() {
  const std::vector<char> bytes = readBytes("lola-sensor-sitting.msgpack");
  lola::FrameDecoder decoder;
  lola::SensorFrame f;
  EXPECT_TRUE(decoder.decodeSensor({bytes.data(), bytes.size()}, f).ok());
  f.angles = {0.0F, 0.0F};
  f.accelerometer = {0.0F, 0.0F, -9.81F};
  lola::FrameBuffer out;
  EXPECT_TRUE(lola::encodeSensor(f, out));
  return {out.bytes().begin(), out.bytes().end()};
}

/// naokick (--stand) against `behaviour`; `sig` after `runFor`; how long it took to end.
StopRun stopAgainst(const std::string& name, PeerBehaviour behaviour, int frames,
                    std::chrono::milliseconds runFor, int sig, bool record = false) {
  const fs::path dir = scratchDir("stop-" + name);
  const fs::path sock = dir / "lola.sock";
  LolaPeer peer(sock.string(), behaviour, uprightSittingFrame(), frames);
  std::vector<std::string> argv = {NAOKICK_BINARY,
                                   "--lola",
                                   sock.string(),
                                   "--stand",
                                   "--no-realtime",
                                   "--report",
                                   (dir / "nao.json").string(),
                                   "--config",
                                   NAOKICK_CONFIG_DIR};
  if (record) argv.insert(argv.end(), {"--record", (dir / "nao.framelog").string()});
  ChildProcess nao(argv, (dir / "nao.txt").string());
  std::this_thread::sleep_for(runFor);
  StopRun run;
  EXPECT_TRUE(nao.running()) << readText(dir / "nao.txt");
  const auto t0 = Clock::now();
  nao.signal(sig);
  // The documented bound is about 1.2 s without a working LoLA, 4.5 s in any case; 20 s is
  // generous for a loaded machine, and before the fix it never ended at all.
  run.exitCode = nao.waitFor(20s);
  run.signalToExit = Clock::now() - t0;
  run.log = readText(dir / "nao.txt");
  if (run.exitCode && fs::exists(dir / "nao.json")) run.report = readJsonFile(dir / "nao.json");
  std::cout << name << ": exit " << (run.exitCode ? std::to_string(*run.exitCode) : "none") << " "
            << std::chrono::duration<double>(run.signalToExit).count() << " s after the "
            << "signal; " << run.report.dump() << "\n";
  return run;
}

TEST(StopBound, ASilentLoLADoesNotKeepNaokickFromExiting) {
  const StopRun r = stopAgainst("silent", PeerBehaviour::Silent, 0, 500ms, SIGTERM);
  ASSERT_TRUE(r.exitCode.has_value()) << r.log;
  EXPECT_EQ(*r.exitCode, 1) << r.log;
  EXPECT_EQ(r.report["exit"], "lost-lola-while-stopping");
}

TEST(StopBound, HalfAFrameThenSilenceDoesNotKeepNaokickFromExiting) {
  const StopRun r = stopAgainst("half", PeerBehaviour::HalfFrame, 80, 1500ms, SIGINT);
  ASSERT_TRUE(r.exitCode.has_value()) << r.log;
  EXPECT_EQ(r.report["exit"], "lost-lola-while-stopping");
  EXPECT_GE(r.report["frames_answered"].get<int>(), 40);
}

TEST(StopBound, ALoLAThatStopsReadingDoesNotFreezeNaokick) {
  const StopRun r = stopAgainst("unread", PeerBehaviour::SendsNeverReads, 0, 3000ms, SIGINT);
  ASSERT_TRUE(r.exitCode.has_value()) << r.log;
  EXPECT_GE(r.report["lola_stopped_reading"].get<int>(), 1) << "counted as lost";
  EXPECT_EQ(r.report["exit"], "lost-lola-while-stopping") << "it leaves at the stall";
}

TEST(StopBound, AFloodOfFramesDoesNotKeepNaokickFromSittingAndExiting) {
  const StopRun r = stopAgainst("flood", PeerBehaviour::Floods, 0, 1000ms, SIGINT, true);
  ASSERT_TRUE(r.exitCode.has_value()) << r.log;
  EXPECT_EQ(r.report["resyncs"].get<int>(), 0);
  EXPECT_GT(r.report["stale_frames_dropped"].get<int>(), 0);
  // --record took answered and stale frames and says so (the ring drops what the disk cannot
  // take in a flood, counted).
  EXPECT_GT(r.report["recorded"]["answered"].get<int>(), 0);
  EXPECT_GT(r.report["recorded"]["stale"].get<int>(), 0);
  EXPECT_EQ(r.report["recorded"]["faulty"].get<int>(), 0);
}

}  // namespace
}  // namespace naokick::test

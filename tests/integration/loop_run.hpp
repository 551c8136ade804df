#pragma once
// Shared pieces of the integration tests: a scratch folder, reading fakelola's report and its
// recording of what crossed the socket.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "child_process.hpp"
#include "naokick/lola/decode.hpp"
#include "naokick/lola/frame_log.hpp"

namespace naokick::test {

namespace fs = std::filesystem;

inline fs::path scratchDir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("naokick-it-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

inline nlohmann::json readJsonFile(const fs::path& p) {
  std::ifstream in(p);
  if (!in) throw std::runtime_error("no report at " + p.string());
  return nlohmann::json::parse(in);
}

inline std::string readText(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline bool waitForSocket(const fs::path& p, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (fs::exists(p)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

/// Everything fakelola recorded, decoded.
struct Recording {
  std::vector<lola::SensorFrame> sensors;
  std::vector<std::uint64_t> sensorTimesNs;
  std::vector<lola::ActuatorFrame> commands;
  std::vector<std::uint64_t> commandTimesNs;
};

inline Recording readRecording(const fs::path& log) {
  Recording rec;
  lola::FrameDecoder decoder;
  for (const lola::LogRecord& r : lola::readFrameLog(log.string())) {
    if (r.direction == lola::Direction::Sensor) {
      lola::SensorFrame f;
      const auto res = decoder.decodeSensor(r.bytes, f);
      if (!res.ok()) throw std::runtime_error("recorded sensor frame: " + res.describe());
      rec.sensors.push_back(f);
      rec.sensorTimesNs.push_back(r.timeNs);
    } else {
      lola::ActuatorFrame f;
      const auto res = decoder.decodeActuator(r.bytes, f);
      if (!res.ok()) throw std::runtime_error("recorded actuator frame: " + res.describe());
      rec.commands.push_back(f);
      rec.commandTimesNs.push_back(r.timeNs);
    }
  }
  return rec;
}

/// fakelola's report holds no invalid reply. One exception, bounded: LoLA frames carry no
/// sequence number, so a reply that arrives just after the next frame went out (a scheduling
/// stall on a shared machine) answers that next frame, and the next frame's own reply then
/// counts as extra. So each missed cycle may explain one extra reply, and no more.
inline void expectNoInvalidReplies(const nlohmann::json& fakeReport) {
  const int missed = fakeReport["missed_cycles"].get<int>();
  for (const auto& [reason, n] : fakeReport["invalid_replies"].items()) {
    if (reason == "extra_replies") {
      EXPECT_LE(n.get<int>(), missed) << "extra replies beyond the missed cycles";
    } else {
      EXPECT_EQ(n.get<int>(), 0) << "invalid replies: " << reason;
    }
  }
}

}  // namespace naokick::test

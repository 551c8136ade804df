#pragma once
// What a fault is, as written on the command line (`--fault stall@200:3s`) or one per line of a
// `--faults FILE`: KIND@FRAME[:ARG]... Frames count like --press-chest-at's (from the first
// client's first frame, across reconnects). Parsing throws std::invalid_argument naming the
// spec and what is wrong in it.

#include <chrono>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace naokick::fakelola {

enum class FaultKind : std::uint8_t {
  Drop,         // drop@F:N        frames F … F+N−1 not sent
  Burst,        // burst@F:N       frames F … F+N−1 held, then sent back to back in one write
  Nan,          // nan@F:KEY[I][:N]           a NaN at KEY[I] for N frames (1)
  Implausible,  // implausible@F:KEY[I]=V[:N] a finite but impossible value V
  Float64,      // float64@F[:N]   every float as msgpack float64 (0xcb) instead of float32
  MissingKey,   // missing_key@F:KEY[:N]      the frame without KEY
  Stall,        // stall@F:3s | stall@F:forever   connection kept, nothing sent
  StopReading,  // stop_reading@F[:3s|forever]    frames still sent, replies not read
  HalfFrame,    // half_frame@F    half of frame F sent, then the connection closed
};

std::string_view faultKindName(FaultKind k);

struct Fault {
  FaultKind kind = FaultKind::Drop;
  std::uint64_t frame = 0;  // the first frame it acts on
  std::uint64_t count =
      1;  // frames it acts on (Drop, Burst, Nan, Implausible, Float64, MissingKey)
  std::chrono::milliseconds duration{0};  // Stall, StopReading; with `forever` set, unused
  bool forever = false;
  std::string key;          // Nan, Implausible, MissingKey: the sensor frame's key
  std::uint32_t index = 0;  // Nan, Implausible: the element of key's array
  float value = 0.0F;       // Implausible
  std::string spec;         // as written, for the report

  /// True for the faults that change a frame's bytes (not when or whether it is sent).
  bool editsBytes() const {
    return kind == FaultKind::Nan || kind == FaultKind::Implausible || kind == FaultKind::Float64 ||
           kind == FaultKind::MissingKey;
  }
  bool covers(std::uint64_t n) const { return n >= frame && n - frame < count; }
};

/// A fault that acted, for the report's `faults_injected`.
struct FaultRecord {
  std::string spec;
  std::string_view kind;
  std::uint64_t frame = 0;   // the first frame it acted on
  std::uint64_t frames = 0;  // frames it changed, dropped or held (0 for stall, stop_reading)
};

/// One spec, e.g. "nan@300:Position[LHipPitch]" or "implausible@300:Accelerometer[2]=1e4:5".
/// An element is a number or, for the 25-joint keys, a joint name.
Fault parseFault(std::string_view spec);

/// A faults file: one spec per line; blank lines and `#` comments ignored. Throws
/// std::invalid_argument naming the file and line.
std::vector<Fault> loadFaults(const std::string& path);

}  // namespace naokick::fakelola

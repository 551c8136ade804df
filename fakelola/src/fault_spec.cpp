#include "naokick/fakelola/fault_spec.hpp"

#include <fmt/format.h>

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <utility>

#include "naokick/lola/joints.hpp"

namespace naokick::fakelola {

namespace {

constexpr std::array<std::pair<std::string_view, FaultKind>, 9> kKinds = {{
    {"drop", FaultKind::Drop},
    {"burst", FaultKind::Burst},
    {"nan", FaultKind::Nan},
    {"implausible", FaultKind::Implausible},
    {"float64", FaultKind::Float64},
    {"missing_key", FaultKind::MissingKey},
    {"stall", FaultKind::Stall},
    {"stop_reading", FaultKind::StopReading},
    {"half_frame", FaultKind::HalfFrame},
}};

// The sensor frame's float arrays and their lengths (a NAO v6 frame).
constexpr std::array<std::pair<std::string_view, std::uint32_t>, 11> kFloatKeys = {{
    {"Accelerometer", 3},
    {"Angles", 2},
    {"Battery", 4},
    {"Current", 25},
    {"FSR", 8},
    {"Gyroscope", 3},
    {"Position", 25},
    {"Sonar", 2},
    {"Stiffness", 25},
    {"Temperature", 25},
    {"Touch", 14},
}};

constexpr std::array<std::string_view, 13> kSensorKeys = {
    "RobotConfig", "Accelerometer", "Angles",      "Battery", "Current", "FSR",      "Gyroscope",
    "Position",    "Sonar",         "Temperature", "Touch",   "Status",  "Stiffness"};

[[noreturn]] void fail(std::string_view spec, const std::string& why) {
  throw std::invalid_argument(fmt::format("fault '{}': {}", spec, why));
}

std::vector<std::string_view> split(std::string_view s, char sep) {
  std::vector<std::string_view> parts;
  for (std::size_t at = s.find(sep); at != std::string_view::npos; at = s.find(sep)) {
    parts.push_back(s.substr(0, at));
    s.remove_prefix(at + 1);
  }
  parts.push_back(s);
  return parts;
}

std::optional<std::uint64_t> number(std::string_view s) {
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc{} || end != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

std::uint64_t count(std::string_view spec, std::string_view s) {
  const auto n = number(s);
  if (!n || *n == 0 || *n > 1000000) fail(spec, fmt::format("'{}' is not a frame count ≥ 1", s));
  return *n;
}

/// "3s", "500ms" or "forever".
void parseDuration(std::string_view spec, std::string_view s, Fault& f) {
  if (s == "forever") {
    f.forever = true;
    return;
  }
  const bool ms = s.ends_with("ms");
  if (!ms && !s.ends_with("s"))
    fail(spec, fmt::format("'{}' is not a duration (3s, 500ms, forever)", s));
  const auto n = number(s.substr(0, s.size() - (ms ? 2 : 1)));
  if (!n || *n == 0 || *n > 3600000)
    fail(spec, fmt::format("'{}' is not a duration (3s, 500ms, forever)", s));
  f.duration = std::chrono::milliseconds(ms ? *n : *n * 1000);
}

void parseKey(std::string_view spec, std::string_view key, Fault& f) {
  for (std::string_view k : kSensorKeys) {
    if (k == key) {
      f.key = key;
      return;
    }
  }
  fail(spec, fmt::format("'{}' is not a sensor frame key", key));
}

/// "Position[LHipPitch]" or "Accelerometer[2]": a float array's key and element.
void parseField(std::string_view spec, std::string_view field, Fault& f) {
  const auto open = field.find('[');
  if (open == std::string_view::npos || !field.ends_with("]"))
    fail(spec, fmt::format("'{}' is not KEY[ELEMENT], e.g. Position[LHipPitch]", field));
  const std::string_view key = field.substr(0, open);
  const std::string_view element = field.substr(open + 1, field.size() - open - 2);
  std::uint32_t length = 0;
  for (const auto& [k, n] : kFloatKeys) {
    if (k == key) length = n;
  }
  if (length == 0) fail(spec, fmt::format("'{}' is not a float array of the sensor frame", key));
  f.key = key;
  if (const auto i = number(element)) {
    if (*i >= length) fail(spec, fmt::format("{} has {} elements, not {}", key, length, *i + 1));
    f.index = static_cast<std::uint32_t>(*i);
    return;
  }
  const auto joint = lola::jointFromName(element);
  if (!joint || length != lola::kJointCount)
    fail(spec, fmt::format("'{}' is not an element of {}", element, key));
  f.index = static_cast<std::uint32_t>(lola::index(*joint));
}

float parseValue(std::string_view spec, std::string_view s) {
  const std::string text(s);
  std::size_t used = 0;
  float v = 0.0F;
  try {
    v = std::stof(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty() || !std::isfinite(v))
    fail(spec, fmt::format("'{}' is not a finite number", s));
  return v;
}

/// The arguments after KIND@FRAME, by kind.
void parseArgs(std::string_view spec, const std::vector<std::string_view>& a, Fault& f) {
  const auto wants = [&](std::size_t min, std::size_t max, const char* form) {
    if (a.size() < min || a.size() > max) fail(spec, fmt::format("expected {}", form));
  };
  switch (f.kind) {
    case FaultKind::Drop:
    case FaultKind::Burst:
      wants(1, 1, f.kind == FaultKind::Drop ? "drop@FRAME:COUNT" : "burst@FRAME:COUNT");
      f.count = count(spec, a[0]);
      if (f.kind == FaultKind::Burst && (f.count < 2 || f.count > 16))
        fail(spec, "a burst is 2 to 16 frames");
      return;
    case FaultKind::Nan:
      wants(1, 2, "nan@FRAME:KEY[ELEMENT][:COUNT]");
      parseField(spec, a[0], f);
      if (a.size() == 2) f.count = count(spec, a[1]);
      return;
    case FaultKind::Implausible: {
      wants(1, 2, "implausible@FRAME:KEY[ELEMENT]=VALUE[:COUNT]");
      const auto eq = a[0].find('=');
      if (eq == std::string_view::npos) fail(spec, "expected KEY[ELEMENT]=VALUE");
      parseField(spec, a[0].substr(0, eq), f);
      f.value = parseValue(spec, a[0].substr(eq + 1));
      if (a.size() == 2) f.count = count(spec, a[1]);
      return;
    }
    case FaultKind::Float64:
      wants(0, 1, "float64@FRAME[:COUNT]");
      if (a.size() == 1) f.count = count(spec, a[0]);
      return;
    case FaultKind::MissingKey:
      wants(1, 2, "missing_key@FRAME:KEY[:COUNT]");
      parseKey(spec, a[0], f);
      if (a.size() == 2) f.count = count(spec, a[1]);
      return;
    case FaultKind::Stall:
      wants(1, 1, "stall@FRAME:DURATION (3s, 500ms, forever)");
      parseDuration(spec, a[0], f);
      return;
    case FaultKind::StopReading:
      wants(0, 1, "stop_reading@FRAME[:DURATION]");
      f.forever = a.empty();
      if (!a.empty()) parseDuration(spec, a[0], f);
      return;
    case FaultKind::HalfFrame:
      wants(0, 0, "half_frame@FRAME");
      return;
  }
}

}  // namespace

std::string_view faultKindName(FaultKind k) {
  for (const auto& [name, kind] : kKinds) {
    if (kind == k) return name;
  }
  return "?";
}

Fault parseFault(std::string_view spec) {
  Fault f;
  f.spec = spec;
  const auto at = spec.find('@');
  if (at == std::string_view::npos) fail(spec, "expected KIND@FRAME[:ARG]...");
  const std::string_view kind = spec.substr(0, at);
  bool known = false;
  for (const auto& [name, k] : kKinds) {
    if (name == kind) {
      f.kind = k;
      known = true;
    }
  }
  if (!known)
    fail(spec, fmt::format("'{}' is not a fault kind (drop, burst, nan, implausible, float64, "
                           "missing_key, stall, stop_reading, half_frame)",
                           kind));
  std::vector<std::string_view> parts = split(spec.substr(at + 1), ':');
  const auto frame = number(parts.front());
  if (!frame) fail(spec, fmt::format("'{}' is not a frame number", parts.front()));
  f.frame = *frame;
  parts.erase(parts.begin());
  parseArgs(spec, parts, f);
  return f;
}

std::vector<Fault> loadFaults(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(fmt::format("cannot read the faults file '{}'", path));
  std::vector<Fault> faults;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    std::string_view s = line;
    if (const auto hash = s.find('#'); hash != std::string_view::npos) s = s.substr(0, hash);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
    if (s.empty()) continue;
    try {
      faults.push_back(parseFault(s));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(fmt::format("{}:{}: {}", path, number, e.what()));
    }
  }
  return faults;
}

}  // namespace naokick::fakelola

#pragma once
// SensorFrame (robot → client) and ActuatorFrame (client → robot) as plain value types,
// one member per LoLA key, in the units LoLA uses (rad, 0–1, °C, A, m/s², rad/s, kg, m).

#include <array>
#include <cstdint>
#include <string_view>

#include "naokick/lola/joints.hpp"

namespace naokick::lola {

/// A short string held in place (LoLA's RobotConfig entries are ≤ 20 characters).
struct FixedString {
  static constexpr std::size_t kCapacity = 32;
  std::array<char, kCapacity> chars{};
  std::uint8_t length = 0;

  std::string_view view() const { return {chars.data(), length}; }
  /// Copies at most kCapacity characters; returns false when s had to be cut.
  bool assign(std::string_view s);
  friend bool operator==(const FixedString& a, const FixedString& b) {
    return a.view() == b.view();
  }
};

/// Index names for the Touch array (14 entries, LoLA order).
enum class Touch : std::size_t {
  ChestButton,
  HeadFront,
  HeadMiddle,
  HeadRear,
  LFootBumperLeft,
  LFootBumperRight,
  LHandBack,
  LHandLeft,
  LHandRight,
  RFootBumperLeft,
  RFootBumperRight,
  RHandBack,
  RHandLeft,
  RHandRight,
  Count
};
inline constexpr std::size_t kTouchCount = static_cast<std::size_t>(Touch::Count);

/// Battery entries as robots actually send them: Charge, Status, Current, Temperature.
/// (Aldebaran's page lists Status third; recorded frames and every team read it second.)
struct Battery {
  float charge = 0.0F;
  float status = 0.0F;
  float current = 0.0F;
  float temperature = 0.0F;
  friend bool operator==(const Battery&, const Battery&) = default;
};

struct SensorFrame {
  JointArray<float> position;            // rad
  JointArray<float> stiffness;           // 0–1
  JointArray<float> temperature;         // °C
  JointArray<float> current;             // A
  JointArray<std::uint8_t> status;       // 0 normal … 3 critical; LoLA sends these as ints
  std::array<float, 3> accelerometer{};  // m/s²; upright and still z ≈ −9.81
  std::array<float, 3> gyroscope{};      // rad/s
  std::array<float, 2> angles{};         // torso angle x, y (rad)
  Battery battery;
  std::array<float, 8> fsr{};                // kg: LFoot FL, FR, RL, RR, then RFoot FL, FR, RL, RR
  std::array<float, kTouchCount> touch{};    // 0.0 / 1.0
  std::array<float, 2> sonar{};              // m: left, right
  std::array<FixedString, 4> robotConfig{};  // BodyId, BodyVersion, HeadId, HeadVersion

  bool touched(Touch t) const { return touch[static_cast<std::size_t>(t)] > 0.5F; }
  friend bool operator==(const SensorFrame&, const SensorFrame&) = default;
};

struct ActuatorFrame {
  JointArray<float> position;    // rad
  JointArray<float> stiffness;   // 0–1
  std::array<float, 3> chest{};  // R, G, B
  std::array<float, 3> lFoot{};
  std::array<float, 3> rFoot{};
  std::array<float, 10> lEar{};
  std::array<float, 10> rEar{};
  std::array<float, 24> lEye{};
  std::array<float, 24> rEye{};
  std::array<float, 12> skull{};
  std::array<bool, 2> sonar{};  // enable left, right; LoLA wants bools here
  friend bool operator==(const ActuatorFrame&, const ActuatorFrame&) = default;
};

/// Which keys an actuator frame carried: LoLA accepts partial maps.
enum class ActuatorKey : std::uint8_t {
  Position,
  Stiffness,
  Chest,
  LFoot,
  RFoot,
  LEar,
  REar,
  LEye,
  REye,
  Skull,
  Sonar,
  Count
};
inline constexpr std::size_t kActuatorKeyCount = static_cast<std::size_t>(ActuatorKey::Count);

/// The size of a sensor frame from a real NAO v6 (two 20-character ids, two "6.0.0").
inline constexpr std::size_t kSensorFrameBytes = 896;
/// The size of an actuator frame with all 11 keys as float32.
inline constexpr std::size_t kActuatorFrameBytes = 786;
/// The largest frame this project reads or writes; anything bigger is malformed.
inline constexpr std::size_t kMaxFrameBytes = 2048;

}  // namespace naokick::lola

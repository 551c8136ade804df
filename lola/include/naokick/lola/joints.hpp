#pragma once
// The 25 joints in LoLA order. One enum, one name table, typed per-joint containers:
// code indexes joints by name (Joint::LKneePitch), never by a bare number.

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

namespace naokick::lola {

enum class Joint : std::size_t {
  HeadYaw,
  HeadPitch,
  LShoulderPitch,
  LShoulderRoll,
  LElbowYaw,
  LElbowRoll,
  LWristYaw,
  LHipYawPitch,  // drives both hips: there is no RHipYawPitch on the NAO
  LHipRoll,
  LHipPitch,
  LKneePitch,
  LAnklePitch,
  LAnkleRoll,
  RHipRoll,
  RHipPitch,
  RKneePitch,
  RAnklePitch,
  RAnkleRoll,
  RShoulderPitch,
  RShoulderRoll,
  RElbowYaw,
  RElbowRoll,
  RWristYaw,
  LHand,
  RHand,
  Count
};

inline constexpr std::size_t kJointCount = static_cast<std::size_t>(Joint::Count);

inline constexpr std::array<std::string_view, kJointCount> kJointNames = {
    "HeadYaw",    "HeadPitch",   "LShoulderPitch", "LShoulderRoll",  "LElbowYaw",
    "LElbowRoll", "LWristYaw",   "LHipYawPitch",   "LHipRoll",       "LHipPitch",
    "LKneePitch", "LAnklePitch", "LAnkleRoll",     "RHipRoll",       "RHipPitch",
    "RKneePitch", "RAnklePitch", "RAnkleRoll",     "RShoulderPitch", "RShoulderRoll",
    "RElbowYaw",  "RElbowRoll",  "RWristYaw",      "LHand",          "RHand"};

constexpr std::size_t index(Joint j) { return static_cast<std::size_t>(j); }
constexpr std::string_view name(Joint j) { return kJointNames[index(j)]; }

/// The joint with this LoLA name, or nothing.
constexpr std::optional<Joint> jointFromName(std::string_view n) {
  for (std::size_t i = 0; i < kJointCount; ++i) {
    if (kJointNames[i] == n) return static_cast<Joint>(i);
  }
  return std::nullopt;
}

/// True for the 11 leg joints (LHipYawPitch … RAnkleRoll, indices 7–17).
constexpr bool isLegJoint(Joint j) {
  return index(j) >= index(Joint::LHipYawPitch) && index(j) <= index(Joint::RAnkleRoll);
}

/// A value per joint, indexed by Joint. Value-initialised: never garbage.
template <typename T>
struct JointArray {
  std::array<T, kJointCount> values{};

  constexpr T& operator[](Joint j) { return values[index(j)]; }
  constexpr const T& operator[](Joint j) const { return values[index(j)]; }
  constexpr T& operator[](std::size_t i) { return values[i]; }
  constexpr const T& operator[](std::size_t i) const { return values[i]; }
  static constexpr std::size_t size() { return kJointCount; }
  constexpr T* data() { return values.data(); }
  constexpr const T* data() const { return values.data(); }
  constexpr void fill(const T& v) { values.fill(v); }
  constexpr auto begin() { return values.begin(); }
  constexpr auto end() { return values.end(); }
  constexpr auto begin() const { return values.begin(); }
  constexpr auto end() const { return values.end(); }
  friend constexpr bool operator==(const JointArray&, const JointArray&) = default;
};

}  // namespace naokick::lola

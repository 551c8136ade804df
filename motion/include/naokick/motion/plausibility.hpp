#pragma once
// Judges each sensor frame against what the body can report, before anything uses it: joints
// within their limits plus a margin, no joint faster than its no-load speed × a margin between
// consecutive frames, accelerometer, gyro, FSR sum, temperatures and battery within what the
// sensors can read. An implausible value is a named fault (field, joint, value), never a target.

#include <array>
#include <cstdint>
#include <string_view>

#include "naokick/lola/frames.hpp"
#include "naokick/model/joint_limits.hpp"
#include "naokick/motion/motion_config.hpp"

namespace naokick::motion {

enum class ImplausibleField : std::uint8_t {
  None,
  Position,  // outside the joint's limits plus the margin (or not finite)
  Speed,     // moved faster than the joint can since the last plausible frame
  Accelerometer,
  Gyroscope,
  Angles,
  Fsr,  // a negative sum, or more than the robot's mass × the margin
  Temperature,
  Status,   // a joint status beyond 0–3
  Battery,  // a charge outside 0–1
  Count
};
inline constexpr std::size_t kImplausibleFieldCount =
    static_cast<std::size_t>(ImplausibleField::Count);
std::string_view implausibleFieldName(ImplausibleField f);

/// Which field, which joint (−1 for none), what value.
struct PlausibilityFault {
  ImplausibleField field = ImplausibleField::None;
  int joint = -1;
  float value = 0.0F;
  bool ok() const { return field == ImplausibleField::None; }
};

class PlausibilityCheck {
 public:
  PlausibilityCheck(const model::JointLimits& limits, const PlausibilityConfig& config,
                    double robotMassKg);

  /// Real-time safe (no allocation, no logging). The first implausible value of `f`, or ok.
  /// A plausible frame becomes the reference for the next frame's speed check.
  PlausibilityFault judge(const lola::SensorFrame& f);
  /// Real-time safe. A cycle passed without a usable frame: the next may have moved further.
  void skipped() { ++cyclesSinceReference_; }
  /// Real-time safe. After a reconnect: no reference, the next frame's speed is not judged.
  void forget() { hasReference_ = false; }

 private:
  PlausibilityFault judgeJoints(const lola::SensorFrame& f) const;
  PlausibilityFault judgeBody(const lola::SensorFrame& f) const;

  lola::JointArray<float> minRad_;
  lola::JointArray<float> maxRad_;
  lola::JointArray<float> maxStepRad_;  // per cycle, with the margin
  PlausibilityConfig config_;
  float maxFsrSumKg_;
  lola::JointArray<float> reference_{};
  bool hasReference_ = false;
  int cyclesSinceReference_ = 1;
};

}  // namespace naokick::motion

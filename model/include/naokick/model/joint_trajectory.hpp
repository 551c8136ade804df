#pragma once
// A whole-body joint trajectory, one pose per 12 ms cycle, computed before it runs (for a
// kick: planned from the model once per kick, outside the tick) and played by the tick. Fixed
// capacity, so playing it allocates nothing. It must start and end on the stand posture, so
// that it joins standing without a jump.

#include <array>
#include <cstddef>
#include <cstdint>

#include "naokick/model/joint_angles.hpp"
#include "naokick/model/side.hpp"

namespace naokick::model {

class JointTrajectory {
 public:
  static constexpr std::size_t kCapacity = 1500;  // 18 s at 83 Hz

  void clear() { size_ = 0; }
  /// Appends one cycle's pose; false when full. Not for the tick (it is for planning).
  bool push(const JointAngles& q, Support support = Support::Both) {
    if (size_ == kCapacity) return false;
    support_[size_] = support;
    poses_[size_++] = q;
    return true;
  }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  const JointAngles& operator[](std::size_t i) const { return poses_[i]; }
  Support support(std::size_t i) const { return support_[i]; }
  const JointAngles& front() const { return poses_[0]; }
  const JointAngles& back() const { return poses_[size_ - 1]; }

 private:
  std::array<JointAngles, kCapacity> poses_{};
  std::array<Support, kCapacity> support_{};
  std::size_t size_ = 0;
};

}  // namespace naokick::model

#pragma once
// A whole-body joint trajectory, one pose per 12 ms cycle, computed before it runs (for a
// kick: planned from the model once per kick, outside the tick) and played by the tick. Fixed
// capacity, so playing it allocates nothing. It must start and end on the stand posture, so
// that it joins standing without a jump.

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>

#include "naokick/model/joint_angles.hpp"
#include "naokick/model/side.hpp"

namespace naokick::model {

class JointTrajectory {
 public:
  static constexpr std::size_t kCapacity = 1500;  // 18 s at 83 Hz

  void clear() {
    size_ = 0;
    balanced_ = true;
  }
  /// Whether the tick's stance balance corrects the support leg while this plays (a kick: yes).
  void setBalanced(bool on) { balanced_ = on; }
  bool balanced() const { return balanced_; }
  /// Appends one cycle's pose; false when full. Not for the tick (it is for planning).
  bool push(const JointAngles& q, Support support = Support::Both) {
    if (size_ == kCapacity) return false;
    support_[size_] = support;
    zmp_[size_] = Eigen::Vector2f::Constant(NAN);
    poses_[size_++] = q;
    return true;
  }
  /// The planned ZMP of cycle i in its support sole's frame (m), where the support foot's
  /// measured centre of pressure should be; not for the tick (planning).
  void setZmpInSupportSole(std::size_t i, const Eigen::Vector2d& zmpM) {
    if (i < size_) zmp_[i] = zmpM.cast<float>();
  }
  /// Replaces cycle i's pose (the kick's commands replace its planned poses); not for the tick.
  void setPose(std::size_t i, const JointAngles& q) {
    if (i < size_) poses_[i] = q;
  }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  const JointAngles& operator[](std::size_t i) const { return poses_[i]; }
  Support support(std::size_t i) const { return support_[i]; }
  /// The planned ZMP of cycle i in its support sole's frame; none where the plan has none.
  std::optional<Eigen::Vector2d> zmpInSupportSole(std::size_t i) const {
    if (i >= size_ || !zmp_[i].allFinite()) return std::nullopt;
    return Eigen::Vector2d(zmp_[i].cast<double>());
  }
  const JointAngles& front() const { return poses_[0]; }
  const JointAngles& back() const { return poses_[size_ - 1]; }

 private:
  std::array<JointAngles, kCapacity> poses_{};
  std::array<Support, kCapacity> support_{};
  std::array<Eigen::Vector2f, kCapacity> zmp_{};
  std::size_t size_ = 0;
  bool balanced_ = true;
};

}  // namespace naokick::model

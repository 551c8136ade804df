#pragma once
// The support leg's sag in single support: its servos hold the body's weight with an error of
// their own (in the physics body at Table II's contact: LKneePitch 0.013 rad, LHipRoll 0.006
// rad, LAnklePitch 0.012 rad), and the kicking foot, carried by that leg, passes beside its
// planned line (LHipRoll's 0.006 rad alone puts it 1.2 mm off; docs/physics.md). This learns
// each support-leg joint's error — what was commanded `latency_frames` ago against what the
// joint measures now — and adds it to the command, a slow integral, so the joint comes to where
// the plan (and the balance) put it. Back in double support the correction is let go.
//
// It acts only while the IMU is alive, like the balance: a kinematic stand-in (fakelola --echo)
// answers with the command itself, a frame late, and that would read as an error. Real-time
// safe: fixed-size arrays only.

#include <array>
#include <cstddef>

#include "naokick/lola/frames.hpp"
#include "naokick/model/joint_trajectory.hpp"
#include "naokick/motion/motion_config.hpp"

namespace naokick::motion {

class SagCompensation {
 public:
  explicit SagCompensation(const SagConfig& config);

  /// Learns from the joints measured now; call every tick that has a sensor frame, before
  /// apply. `support` is the support of the pose about to be commanded.
  void observe(const lola::SensorFrame& sensors, Support support, bool imuLive);
  /// Remembers `q` (the pose as planned and balanced) as this tick's command and adds the
  /// correction; every tick, with or without sensors. Joints that are not learning let their
  /// correction go, `release_per_frame` of it a frame. Returns the largest correction (rad).
  double apply(JointAngles& q, Support support);

  double maxCorrectionRad() const { return maxApplied_; }
  const lola::JointArray<double>& correction() const { return correction_; }

 private:
  static constexpr std::size_t kHistory = 8;  // > any latency_frames the config allows
  /// The joints learning in this support: null in double support or when not live.
  const lola::JointArray<bool>* learning(Support support) const;

  SagConfig config_;
  lola::JointArray<bool> learnsOnLeft_{};   // config.joints on the left leg
  lola::JointArray<bool> learnsOnRight_{};  // … and on the right
  std::array<JointAngles, kHistory> commanded_{};
  std::size_t ticks_ = 0;  // commands remembered so far
  bool live_ = false;      // enabled and the IMU alive at the last observe
  lola::JointArray<double> correction_{};
  double maxApplied_ = 0.0;
};

}  // namespace naokick::motion

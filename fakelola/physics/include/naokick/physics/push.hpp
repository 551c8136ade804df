#pragma once
// Outside pushes on the physics body's torso (fakelola --sim --push-at, --push): a horizontal
// force in the world frame at the torso's CoM for a time, to see whether the module's stand or
// walk carries it. Times are on fakelola's frame clock: frame n starts at n × 12 ms, frame 0
// being the first client's first frame (as --press-chest-at counts and the outcome's fell_at_s
// reads), so a push and the fall it causes are on one clock.

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

namespace naokick::physics {

/// Harder than any test or sweep needs: 200 N on the 5.4 kg body is ≈ 3.8 g.
inline constexpr double kMaxPushForceN = 200.0;
inline constexpr double kDefaultPushDurationS = 0.1;
/// `--push FRAME,FX,FY`'s length: 8 frames (96 ms), as before --push-at.
inline constexpr int kFramePushFrames = 8;

struct Push {
  double atS = 0.0;                                  // start, on the frame clock
  Eigen::Vector2d forceN = Eigen::Vector2d::Zero();  // world frame
  double durationS = kDefaultPushDurationS;
  double appliedS = 0.0;  // how long it has acted so far (the body held or the run over: less)
  double impulseNs() const { return forceN.norm() * durationS; }
  /// Whether a physics step whose middle is at `midS` (frame clock) is inside the push.
  bool covers(double midS) const { return midS >= atS && midS < atS + durationS; }
};

/// "T:FX,FY[:DURATION_S]" (s, N, N, s). Throws std::invalid_argument naming the spec and what
/// is wrong in it: a missing or extra field, a non-number, a negative time, a duration not > 0,
/// a force over kMaxPushForceN. Not real-time safe.
Push parsePushAt(std::string_view spec);
/// The older "FRAME,FX,FY": kFramePushFrames frames from FRAME's start; the same checks.
Push parseFramePush(std::string_view spec);

/// The torso's pushes and how long each acted. Real-time safe per step once built.
class PushSchedule {
 public:
  void add(const Push& p) { pushes_.push_back(p); }
  /// The sum of the pushes acting over a physics step of `dtS` whose middle is at `midS`, each
  /// one's appliedS counted up by dtS.
  Eigen::Vector2d apply(double midS, double dtS);
  const std::vector<Push>& pushes() const { return pushes_; }

 private:
  std::vector<Push> pushes_;
};

}  // namespace naokick::physics

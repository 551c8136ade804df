#pragma once
// The module's lifecycle and its tick. Pure computation on data it owns: one call per LoLA
// frame, no heap allocation, no locks, no I/O (the caller moves bytes and writes logs).
//
//   Limp ──stand──► StandingUp ──► Standing ──sit──► SittingDown ──► Releasing ──► Done
//     │                 └────────────sit───│──────────────▲                          ▲
//     │                        play ▼      │ end                                     │
//     │                          Playing ──┘ (a planned trajectory, e.g. a kick)      │
//     └──────────────────────────────────stop (already limp)─────────────────────────┘
//
// Limp and Done command the measured pose with stiffness 0: the robot is left as it is.

#include <cstdint>
#include <string_view>

#include "naokick/lola/frames.hpp"
#include "naokick/motion/joint_motion.hpp"
#include "naokick/motion/joint_path.hpp"
#include "naokick/motion/joint_trajectory.hpp"
#include "naokick/motion/motion_config.hpp"
#include "naokick/motion/safety_filter.hpp"
#include "naokick/motion/sag_compensation.hpp"
#include "naokick/motion/stance_balance.hpp"

namespace naokick::motion {

enum class State : std::uint8_t {
  Limp,
  StandingUp,
  Standing,
  Playing,
  SittingDown,
  Releasing,
  Done
};
std::string_view stateName(State s);

/// What the outside world asks of this tick (chest presses are read from the frame itself).
struct Requests {
  bool stand = false;  // e.g. --stand on the command line
  bool stop = false;   // SIGINT/SIGTERM: sit down and finish
  /// Play this trajectory once the robot stands (it must start and end on the stand posture).
  /// The module keeps a pointer: the trajectory must outlive the play.
  const JointTrajectory* play = nullptr;
};

class MotionModule {
 public:
  explicit MotionModule(const MotionConfig& config);

  /// Real-time. A valid sensor frame arrived: advance one cycle and return the command.
  const lola::ActuatorFrame& tick(const lola::SensorFrame& sensors, const Requests& requests);
  /// Real-time. A frame arrived that failed to decode: repeat the last safe command; after
  /// safety.lost_frames_limp of them in a row, sit down from where the command is.
  const lola::ActuatorFrame& tickWithoutSensors(const Requests& requests);
  /// Real-time. The socket was lost and is back: the robot may have moved or gone limp, so
  /// the next command starts from the measured pose of the next frame, never from the old one.
  void onReconnect() { resyncPending_ = true; }

  State state() const { return state_; }
  /// How many trajectories have been played to their end.
  std::uint64_t playsCompleted() const { return playsCompleted_; }
  /// Not real-time safe (for checking a plan before it is handed over): does `t` start and end
  /// within `toleranceRad` of the stand posture on every joint?
  bool joinsStand(const JointTrajectory& t, double toleranceRad = 1e-6) const;
  /// True once the robot is seated, stiffness 0 has been commanded, and the module may exit.
  bool finished() const { return state_ == State::Done; }
  const lola::ActuatorFrame& lastCommand() const { return command_; }
  const SafetyFilter& safety() const { return safety_; }
  const StanceBalance& balance() const { return balance_; }
  const SagCompensation& sag() const { return sag_; }
  std::uint64_t ticks() const { return ticks_; }

 private:
  void resync(const lola::SensorFrame& sensors);
  void startStandUp(const lola::SensorFrame& sensors);
  void startSitDown();
  void holdMeasured(const lola::SensorFrame& sensors);
  void advance();
  void finalise();

  const MotionConfig& config_;
  SafetyFilter safety_;
  StanceBalance balance_;
  SagCompensation sag_;
  JointMotion motion_;
  JointPath sitPath_;  // the sit-down, through config.sit.waypointsRad
  State state_ = State::Limp;
  lola::ActuatorFrame command_;
  JointAngles position_;      // the motion's pose this tick, before the safety filter
  JointStiffness stiffness_;  // the motion's stiffness this tick
  const JointTrajectory* playing_ = nullptr;
  const JointTrajectory* lastPlayed_ = nullptr;  // a trajectory is played once per request
  std::size_t playIndex_ = 0;
  std::uint64_t playsCompleted_ = 0;
  bool chestWasDown_ = false;
  bool standRequested_ = false;
  bool resyncPending_ = true;  // the first frame is a "reconnect" too
  int faultyInARow_ = 0;
  std::uint64_t ticks_ = 0;
};

}  // namespace naokick::motion

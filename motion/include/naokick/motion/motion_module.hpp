#pragma once
// The module's lifecycle and its tick. Pure computation on data it owns: one call per LoLA
// frame, no heap allocation, no locks, no I/O (the caller moves bytes and writes logs).
//
//   Limp ──stand──► StandingUp ──► Standing ──sit──► SittingDown ──► Releasing ──► Done
//     │                 └────────────sit───│──────────────▲                          ▲
//     │                        play ▼      │ end          │                          │
//     │                          Playing ──┘ (a planned trajectory, e.g. a kick)      │
//     │   any active state ──fault──► Holding ──(hold 0.5 s)──┘                       │
//     │   any moving state ──fall──► FallSafe ──(pose held)──────────► Releasing        │
//     └──────────────────────────────────stop (already limp)─────────────────────────┘
//
// Every sensor frame is judged first (PlausibilityCheck): an implausible one is handled like a
// frame that failed to decode. A critical joint temperature or battery sits the robot down; a
// motion that overruns its deadline, or cannot be planned within deadline.max_path_s, sits down
// (or, when the sit-down itself is what failed, lets go where it is). See docs/safety.md.
//
// Limp and Done command the measured pose with stiffness 0: the robot is left as it is. A fault
// (onFault: the tick threw, the answer could not be encoded) holds the last safe command, then
// sits down and releases whatever was asked: never a dead process with stiff joints.

#include <array>
#include <cstdint>
#include <string_view>

#include "naokick/lola/frames.hpp"
#include "naokick/model/joint_trajectory.hpp"
#include "naokick/model/robot.hpp"
#include "naokick/motion/fall_detector.hpp"
#include "naokick/motion/joint_motion.hpp"
#include "naokick/motion/joint_path.hpp"
#include "naokick/motion/motion_config.hpp"
#include "naokick/motion/plausibility.hpp"
#include "naokick/motion/robot_limits.hpp"
#include "naokick/motion/safety_filter.hpp"
#include "naokick/motion/sag_compensation.hpp"
#include "naokick/motion/stance_balance.hpp"

namespace naokick::motion {

using model::JointTrajectory;

enum class State : std::uint8_t {
  Limp,
  StandingUp,
  Standing,
  Playing,
  SittingDown,
  Releasing,
  Holding,   // after a fault: the last safe command held, then the sit-down
  FallSafe,  // a fall: legs soft, head and arms in, held, then Releasing
  Done
};
std::string_view stateName(State s);

/// What went wrong at the loop's boundary (the first one is kept).
enum class Fault : std::uint8_t { None, TickThrew, EncodeFailed };
std::string_view faultName(Fault f);

/// Why the module itself stopped what it was doing (the first one is kept).
enum class SafetyStop : std::uint8_t {
  None,
  LostFrames,      // safety.lost_frames_limp faulty or implausible frames in a row
  MotionTooLong,   // a path longer than deadline.max_path_s: refused
  MotionDeadline,  // a motion ran past its planned duration plus deadline.margin_s
  JointHot,        // robot_limits: a critical joint temperature or status
  BatteryEmpty,    // robot_limits: a critical battery charge
  Fall
};
std::string_view safetyStopName(SafetyStop s);

/// What the module counted, for the report after the run (plain data, written in the tick).
struct MotionStats {
  std::array<std::uint64_t, kImplausibleFieldCount> implausibleByField{};
  std::uint64_t implausibleFrames = 0;
  PlausibilityFault lastImplausible;
  std::uint64_t falls = 0;
  std::uint64_t deadlineFaults = 0;  // overruns and refused paths
  SafetyStop stop = SafetyStop::None;
};

/// A motion changed under way (a walk's new velocity): while `from` plays, at its cycle `at`,
/// go on with `with`, whose first pose must be `from`'s at `at`. Taken once; one that comes too
/// late (`from` has passed `at` or is no longer playing) or does not join is ignored, and the
/// play goes on as it was.
struct Continuation {
  const JointTrajectory* from = nullptr;
  std::size_t at = 0;
  const JointTrajectory* with = nullptr;
};

/// What the outside world asks of this tick (chest presses are read from the frame itself).
struct Requests {
  bool stand = false;  // e.g. --stand on the command line
  bool stop = false;   // SIGINT/SIGTERM: sit down and finish
  /// Play this trajectory once the robot stands (it must start and end on the stand posture).
  /// The module keeps a pointer: the trajectory must outlive the play.
  const JointTrajectory* play = nullptr;
  /// While playing: where to go on with another trajectory (the module keeps the pointers).
  Continuation continuation{};
};

class MotionModule {
 public:
  /// Keeps references to both: they must outlive the module (const data, loaded once).
  MotionModule(const model::Robot& robot, const MotionConfig& config);

  /// Real-time. A decoded sensor frame arrived: judged for plausibility first (an implausible
  /// one is counted in stats() and answered like tickWithoutSensors), then the robot's limits
  /// and a fall, then one cycle; returns the command.
  const lola::ActuatorFrame& tick(const lola::SensorFrame& sensors, const Requests& requests);
  /// Real-time. A frame arrived that failed to decode: repeat the last safe command; after
  /// safety.lost_frames_limp of them in a row, sit down from where the command is.
  const lola::ActuatorFrame& tickWithoutSensors(const Requests& requests);
  /// Real-time. The socket was lost and is back: the robot may have moved or gone limp, so
  /// the next command starts from the measured pose of the next frame, never from the old one.
  void onReconnect() { resyncPending_ = true; }
  /// Real-time. Something failed at the loop's boundary: from the next tick on, hold the last
  /// safe command for kFaultHoldS, then sit down and release — whatever was playing or asked.
  /// Limp stays limp (and finishes); a sit-down already on its way goes on.
  void onFault(Fault fault) noexcept;
  static constexpr double kFaultHoldS = 0.5;
  /// Real-time. The last resort when even the fault's tick failed: the last safe command, its
  /// stiffness let down at the safety filter's rate; Done once it is 0 everywhere.
  const lola::ActuatorFrame& releaseLastSafeCommand() noexcept;
  Fault fault() const { return fault_; }

  State state() const { return state_; }
  /// How many trajectories have been played to their end (a continued one counts once).
  std::uint64_t playsCompleted() const { return playsCompleted_; }
  /// What plays now and its next cycle (null when nothing plays), for whoever plans its
  /// continuation; continuations taken, and ignored because they did not join.
  const JointTrajectory* playing() const { return playing_; }
  std::size_t playIndex() const { return playIndex_; }
  std::uint64_t continuationsTaken() const { return continuationsTaken_; }
  std::uint64_t continuationsNotJoining() const { return continuationsNotJoining_; }
  /// Not real-time safe (for checking a plan before it is handed over): does `t` start and end
  /// within `toleranceRad` of the stand posture on every joint?
  bool joinsStand(const JointTrajectory& t, double toleranceRad = 1e-6) const;
  /// True once the robot is seated, stiffness 0 has been commanded, and the module may exit.
  bool finished() const { return state_ == State::Done; }
  const lola::ActuatorFrame& lastCommand() const { return command_; }
  const SafetyFilter& safety() const { return safety_; }
  const StanceBalance& balance() const { return balance_; }
  const SagCompensation& sag() const { return sag_; }
  const MotionStats& stats() const { return stats_; }
  const RobotLimits& robotLimits() const { return limits_; }
  const FallDetector& fallDetector() const { return fall_; }
  std::uint64_t ticks() const { return ticks_; }

 private:
  void resync(const lola::SensorFrame& sensors);
  void handleRequests(const lola::SensorFrame& sensors, const Requests& requests);
  /// The robot's limits and a fall, judged on a plausible frame.
  void guardRobot(const lola::SensorFrame& sensors);
  /// The last command again (a faulty or implausible frame); after too many, sit down.
  const lola::ActuatorFrame& repeatLastCommand(const Requests& requests);
  void startStandUp(const lola::SensorFrame& sensors);
  void startSitDown();
  void startFallSafe();
  /// Hold the pose, let the stiffness go: Releasing, then Done.
  void releaseHere();
  void stopBySafety(SafetyStop why);
  /// The running motion must end within `plannedS` plus the margin.
  void armDeadline(double plannedS);
  bool pathTooLong(double durationS);
  void checkDeadline();
  void holdMeasured(const lola::SensorFrame& sensors);
  void advance();
  /// A continuation asked while playing is kept for its cycle when it joins.
  void noteContinuation(const Continuation& c);
  /// At the kept continuation's cycle: go on with it.
  void takeContinuation();
  /// The plan's ZMP for the pose the sensors answer now (sag.latency_frames back); none when
  /// nothing is playing or the plan has none there.
  std::optional<Eigen::Vector2d> plannedZmpAnswered() const;
  void finalise();
  /// The stiffness that last passed the filter is 0 on every joint.
  bool released() const;

  const model::Robot& robot_;
  const MotionConfig& config_;
  SafetyFilter safety_;
  StanceBalance balance_;
  SagCompensation sag_;
  JointMotion motion_;
  JointPath sitPath_;  // the sit-down, through config.sit.waypointsRad
  PlausibilityCheck plausibility_;
  RobotLimits limits_;
  FallDetector fall_;
  MotionStats stats_;
  std::uint64_t stateTicks_ = 0;     // since the running motion started
  std::uint64_t deadlineTicks_ = 0;  // its deadline
  std::uint64_t fallHoldTicks_ = 0;
  State state_ = State::Limp;
  lola::ActuatorFrame command_;
  JointAngles position_;      // the motion's pose this tick, before the safety filter
  JointStiffness stiffness_;  // the motion's stiffness this tick
  const JointTrajectory* playing_ = nullptr;
  const JointTrajectory* lastPlayed_ = nullptr;  // a trajectory is played once per request
  std::size_t playIndex_ = 0;
  std::uint64_t playsCompleted_ = 0;
  Continuation pending_;
  Continuation notJoining_;  // the last one judged not to join (not judged again)
  std::uint64_t continuationsTaken_ = 0;
  std::uint64_t continuationsNotJoining_ = 0;
  bool chestWasDown_ = false;
  bool standRequested_ = false;
  bool resyncPending_ = true;  // the first frame is a "reconnect" too
  int faultyInARow_ = 0;
  std::uint64_t ticks_ = 0;
  Fault fault_ = Fault::None;
  std::uint64_t holdTicks_ = 0;
};

}  // namespace naokick::motion

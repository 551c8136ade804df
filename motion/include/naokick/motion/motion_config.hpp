#pragma once
// The tick's settings from config/motion.yaml — stand, sit, safety, balance, sag — checked
// against the robot's body (model::Robot) before the module ever sets a stiffness.

#include <array>
#include <filesystem>
#include <string_view>
#include <vector>

#include "naokick/config/config_dir.hpp"
#include "naokick/lola/cycle.hpp"
#include "naokick/lola/joints.hpp"
#include "naokick/model/joint_angles.hpp"
#include "naokick/model/robot.hpp"
#include "naokick/model/side.hpp"

namespace naokick::motion {

using model::JointAngles;
using model::JointStiffness;
using model::Support;

struct StandConfig {
  JointAngles postureRad;  // legs by IK from model.stand, upper body from motion.yaml
  double durationS = 3.0;
  double stiffnessRampS = 1.0;
  JointStiffness stiffness;  // target per joint, from the per-group values
};

struct SitConfig {
  JointAngles postureRad;                 // the crouch: the last waypoint
  std::vector<JointAngles> waypointsRad;  // the path down, each CoM over the feet (sit_down_path)
  model::StandNumbers crouch;             // hip height, torso pitch, CoM offset of the crouch
  double durationS = 3.0;
  double stiffnessReleaseS = 0.5;
};

struct SafetyConfig {
  double speedFraction = 0.9;      // of the no-load speed, per tick
  double stiffnessRatePerS = 2.0;  // stiffness change per second, at most
  int lostFramesLimp = 25;         // consecutive faulty frames before sitting down
};

/// Feedback of the torso's tilt into the support leg in single support (stance_balance.hpp).
struct BalanceConfig {
  bool enabled = true;
  double rollGain = 0.0;       // rad of correction per rad of roll error
  double rollRateGainS = 0.0;  // rad per rad/s of gyro x
  double pitchGain = 0.0;
  double pitchRateGainS = 0.0;
  double rollHipShare = 0.0;   // of the roll correction at the hip (the rest at the ankle)
  double pitchHipShare = 0.0;  // of the pitch correction at the hip
  double maxCorrectionRad = 0.0;
  /// A leg's correction once both feet are down is let go by this share a frame (1: at once); a
  /// leg in the air is let go of at once.
  double releasePerFrame = 1.0;
  /// The support foot's centre of pressure (FSRs) this far from the plan's ZMP or farther adds a
  /// correction (foot damping, StanceBalance).
  double copDeadBandM = 0.0;
  double copPitchGainRadPerM = 0.0;  // rad of ankle give per m of CoP error past the band, along x
  double copRollGainRadPerM = 0.0;   // the same along y
  double copMinLoadKg = 0.0;         // the support foot's FSRs carry less: no CoP, no correction
};

/// The support leg's sag learnt from its joint errors (motion.yaml `sag`, SagCompensation).
/// The support-leg joints the sag compensation may learn, in SagConfig::joints' order: a joint's
/// LoLA name is "L" or "R" and this. Not HipYawPitch: both legs share its motor.
inline constexpr std::array<std::string_view, 5> kSagJointNames{"HipRoll", "HipPitch", "KneePitch",
                                                                "AnklePitch", "AnkleRoll"};

struct SagConfig {
  bool enabled = false;
  double gainPerFrame = 0.0;      // of a joint's error added to its correction each frame
  int latencyFrames = 3;          // frames from a command to the joints answering to it
  double maxCorrectionRad = 0.0;  // per joint
  double releasePerFrame = 0.0;   // of the correction let go each frame in double support
  /// Which support-leg joints learn, one per kSagJointNames.
  std::array<bool, 5> joints{};
};

/// What a sensor frame's values can be (plausibility.hpp): beyond these, the body did not send
/// them. motion.yaml `plausibility`.
struct PlausibilityConfig {
  double jointRangeMarginRad = 0.15;  // beyond a joint's limits
  double jointSpeedMargin = 4.0;      // × the no-load speed, between consecutive frames
  double maxAccelerationMPerS2 = 160.0;
  double maxGyroRadPerS = 35.0;
  double fsrMassMargin = 4.0;  // the FSR sum ≤ this × the robot's mass
  double minTemperatureC = -20.0;
  double maxTemperatureC = 150.0;
};

/// How long a motion may take (motion.yaml `deadline`): its planned duration plus `marginS`;
/// no stand-up, sit-down or fall path longer than `maxPathS`.
struct DeadlineConfig {
  double marginS = 1.0;
  double maxPathS = 10.0;
};

/// The robot's own limits (robot_limits.hpp, motion.yaml `robot_limits`).
struct RobotLimitsConfig {
  double temperatureWarnC = 68.0;
  double temperatureCriticalC = 74.0;
  int statusWarn = 1;            // LoLA's joint Status: 1 hot, 2 very hot, 3 critical
  int statusCritical = 2;        // the DCM has cut the stiffness by > 30 %: sit while it still can
  double batteryWarn = 0.3;      // charge, 0–1
  double batteryCritical = 0.1;  // charge, 0–1
  int confirmFrames = 42;        // a level must hold this many frames in a row
};

/// Fall detection and the fall-safe pose (fall_detector.hpp, motion.yaml `fall`).
struct FallConfig {
  bool enabled = true;
  double tiltRad = 0.785;  // the torso's tilt from upright (Angles or the accelerometer)
  int confirmFrames = 3;
  double legStiffness = 0.1;
  double upperStiffness = 0.4;                // head and arms, while they move into place
  double holdS = 1.0;                         // the fall-safe pose is held, then the stiffness goes
  double headPitchFallingForwardRad = -0.6;   // head back, away from the ground
  double headPitchFallingBackwardRad = 0.45;  // chin to the chest
  double shoulderPitchRad = 1.5;  // arms in, along the body (left arm; the right mirrored)
  double shoulderRollRad = 0.1;
  double elbowYawRad = 0.0;
  double elbowRollRad = -0.3;
};

struct MotionConfig {
  StandConfig stand;
  SitConfig sit;
  SafetyConfig safety;
  BalanceConfig balance;
  SagConfig sag;
  PlausibilityConfig plausibility;
  DeadlineConfig deadline;
  RobotLimitsConfig robotLimits;
  FallConfig fall;
  /// A played trajectory is commanded this far ahead of its plan (servo_lead.hpp), s.
  double servoLeadS = 0.0;
};

/// Loads motion.yaml from `configDir` and computes the stand posture's and the sit-down's legs
/// by IK on `robot`. Throws config::ConfigError naming the file and key at fault, including a
/// posture outside a joint's limits or a stand the legs cannot reach. Not real-time safe.
MotionConfig loadMotionConfig(const model::Robot& robot, const config::ConfigDir& configDir);

/// The LoLA cycle, as the tick's code names it.
using lola::kCycleS;

}  // namespace naokick::motion

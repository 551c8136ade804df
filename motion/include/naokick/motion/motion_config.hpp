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

struct MotionConfig {
  StandConfig stand;
  SitConfig sit;
  SafetyConfig safety;
  BalanceConfig balance;
  SagConfig sag;
};

/// Loads motion.yaml from `configDir` and computes the stand posture's and the sit-down's legs
/// by IK on `robot`. Throws config::ConfigError naming the file and key at fault, including a
/// posture outside a joint's limits or a stand the legs cannot reach. Not real-time safe.
MotionConfig loadMotionConfig(const model::Robot& robot, const config::ConfigDir& configDir);

/// The LoLA cycle, as the tick's code names it.
using lola::kCycleS;

}  // namespace naokick::motion

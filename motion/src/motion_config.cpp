#include "naokick/motion/motion_config.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "naokick/config/yaml_reader.hpp"
#include "naokick/motion/kinematics/stand_posture.hpp"
#include "naokick/motion/sit_down_path.hpp"

namespace naokick::motion {
namespace {

using config::YamlNode;
using lola::Joint;

void checkPosture(const YamlNode& section, const std::string& key, const JointAngles& q,
                  const config::JointLimits& limits) {
  for (std::size_t i = 0; i < lola::kJointCount; ++i) {
    if (!limits[i].contains(q[i])) {
      section.child(key).fail(fmt::format("{} = {} rad is outside its limits [{}, {}]",
                                          lola::kJointNames[i], q[i], limits[i].minRad,
                                          limits[i].maxRad));
    }
  }
}

/// The head, arm and hand joints; leg joints are refused (they come from the IK).
JointAngles upperBody(const YamlNode& section, const std::string& key) {
  const YamlNode m = section.child(key);
  if (!m.node().IsMap()) m.fail("is not a map of joint names");
  for (const auto& kv : m.node()) {
    const auto name = kv.first.as<std::string>();
    const auto joint = lola::jointFromName(name);
    if (!joint) m.fail(fmt::format("unknown joint '{}'", name));
    if (lola::isLegJoint(*joint)) {
      m.fail(fmt::format(
          "{} is a leg joint: the legs come from leg IK (the stand numbers in nao_v6.yaml, the "
          "sit's crouch)",
          name));
    }
  }
  JointAngles q{};
  for (std::size_t i = 0; i < lola::kJointCount; ++i) {
    if (!lola::isLegJoint(static_cast<Joint>(i)))
      q[i] = m.number(std::string(lola::kJointNames[i]));
  }
  return q;
}

JointStiffness groupStiffness(const YamlNode& s) {
  const double head = s.number("head", 0.0, 1.0);
  const double arms = s.number("arms", 0.0, 1.0);
  const double legs = s.number("legs", 0.0, 1.0);
  const double hands = s.number("hands", 0.0, 1.0);
  JointStiffness out;
  for (std::size_t i = 0; i < lola::kJointCount; ++i) {
    const auto j = static_cast<Joint>(i);
    if (j == Joint::HeadYaw || j == Joint::HeadPitch) {
      out[i] = head;
    } else if (j == Joint::LHand || j == Joint::RHand) {
      out[i] = hands;
    } else if (lola::isLegJoint(j)) {
      out[i] = legs;
    } else {
      out[i] = arms;
    }
  }
  return out;
}

}  // namespace

MotionConfig loadMotionConfig(const std::filesystem::path& dir) {
  MotionConfig c;
  c.limits = config::loadJointLimits(dir / "joints.yaml");
  c.model = kinematics::loadRobotModel(dir / "nao_v6.yaml");
  const YamlNode root = YamlNode::load(dir / "motion.yaml");

  const YamlNode stand = root.child("stand");
  const JointAngles upper = upperBody(stand, "upper_body_rad");
  checkPosture(stand, "upper_body_rad", upper, c.limits);
  c.stand.postureRad = kinematics::standPosture(c.model, c.limits, upper);
  c.stand.durationS = stand.number("duration_s", 0.5, 30.0);
  c.stand.stiffnessRampS = stand.number("stiffness_ramp_s", 0.05, 10.0);
  c.stand.stiffness = groupStiffness(stand.child("stiffness"));

  const YamlNode sit = root.child("sit");
  const JointAngles sitUpper = upperBody(sit, "upper_body_rad");
  checkPosture(sit, "upper_body_rad", sitUpper, c.limits);
  const YamlNode crouch = sit.child("crouch");
  c.sit.crouch.hipHeightM =
      crouch.number("hip_height_m", c.model.footHeightM, c.model.stand.hipHeightM);
  c.sit.crouch.feetApartM = c.model.stand.feetApartM;
  c.sit.crouch.torsoPitchRad = crouch.number("torso_pitch_rad", -0.5, 1.0);
  c.sit.crouch.comForwardM = crouch.number("com_forward_m", -0.05, 0.05);
  const int waypoints = static_cast<int>(sit.number("waypoints", 1, 50));
  c.sit.waypointsRad = sitDownWaypoints(c.model, c.limits, c.stand.postureRad, sitUpper,
                                        c.sit.crouch, waypoints, "motion.yaml: sit.crouch");
  c.sit.postureRad = c.sit.waypointsRad.back();
  c.sit.durationS = sit.number("duration_s", 0.5, 30.0);
  c.sit.stiffnessReleaseS = sit.number("stiffness_release_s", 0.05, 10.0);

  const YamlNode safety = root.child("safety");
  c.safety.speedFraction = safety.number("speed_fraction", 0.05, 1.0);
  c.safety.stiffnessRatePerS = safety.number("stiffness_rate_per_s", 0.1, 100.0);
  c.safety.lostFramesLimp = static_cast<int>(safety.number("lost_frames_limp", 1, 10000));
  const YamlNode rt = root.child("realtime");
  c.realtime.motionPriority = static_cast<int>(rt.number("motion_priority", 0, 99));
  c.realtime.visionPriority = static_cast<int>(rt.number("vision_priority", 0, 99));
  if (c.realtime.motionPriority > 0 && c.realtime.visionPriority >= c.realtime.motionPriority) {
    rt.child("vision_priority")
        .fail(fmt::format("{} must be below motion_priority {} (vision must never delay a tick)",
                          c.realtime.visionPriority, c.realtime.motionPriority));
  }
  c.realtime.motionCpu = static_cast<int>(rt.number("motion_cpu", -1, 1023));
  c.realtime.lockMemory = rt.boolean("lock_memory");
  c.realtime.prefaultStackKib = static_cast<int>(rt.number("prefault_stack_kib", 0, 8192));
  c.realtime.overrunBudgetUs = static_cast<int>(rt.number("overrun_budget_us", 50, 12000));
  const YamlNode bal = root.child("balance");
  c.balance.enabled = bal.boolean("enabled");
  c.balance.rollGain = bal.number("roll_gain", 0.0, 10.0);
  c.balance.rollRateGainS = bal.number("roll_rate_gain_s", 0.0, 1.0);
  c.balance.pitchGain = bal.number("pitch_gain", 0.0, 10.0);
  c.balance.pitchRateGainS = bal.number("pitch_rate_gain_s", 0.0, 1.0);
  c.balance.rollHipShare = bal.number("roll_hip_share", 0.0, 1.0);
  c.balance.pitchHipShare = bal.number("pitch_hip_share", 0.0, 1.0);
  c.balance.maxCorrectionRad = bal.number("max_correction_rad", 0.0, 0.3);
  const YamlNode sag = root.child("sag");
  c.sag.enabled = sag.boolean("enabled");
  const double latency = sag.number("latency_frames", 1, 7);
  if (latency != std::round(latency)) sag.child("latency_frames").fail("must be a whole number");
  c.sag.latencyFrames = static_cast<int>(latency);
  c.sag.gainPerFrame = sag.number("gain_per_frame", 0.0, 1.0);
  // An integral that sees its own effect L frames late, c += g·(sag − c[L frames ago]), is
  // stable only below g = 2·sin(π / (2·(2L + 1))): 0.445 at L = 3.
  const double stableBelow = 2.0 * std::sin(std::numbers::pi / (2.0 * (2.0 * latency + 1.0)));
  if (c.sag.gainPerFrame >= stableBelow) {
    sag.child("gain_per_frame")
        .fail(fmt::format("{} oscillates with latency_frames = {}: keep it below {:.3f}",
                          c.sag.gainPerFrame, c.sag.latencyFrames, stableBelow));
  }
  c.sag.maxCorrectionRad = sag.number("max_correction_rad", 0.0, 0.1);
  c.sag.releasePerFrame = sag.number("release_per_frame", 0.0, 1.0);
  const YamlNode sagJoints = sag.child("joints");
  if (!sagJoints.node().IsSequence()) sagJoints.fail("must be a list of joint names");
  for (const YAML::Node& n : sagJoints.node()) {
    const std::string name = n.IsScalar() ? n.as<std::string>() : std::string();
    const auto it = std::find(kSagJointNames.begin(), kSagJointNames.end(), name);
    if (it == kSagJointNames.end()) {
      sagJoints.fail(
          fmt::format("'{}' is not one of HipRoll, HipPitch, KneePitch, AnklePitch, "
                      "AnkleRoll (HipYawPitch is shared by both legs)",
                      name));
    }
    c.sag.joints[static_cast<std::size_t>(it - kSagJointNames.begin())] = true;
  }
  // The stiffness ramps must be possible within the safety filter's stiffness rate.
  const double maxStiffness = *std::max_element(c.stand.stiffness.begin(), c.stand.stiffness.end());
  if (maxStiffness / c.stand.stiffnessRampS > c.safety.stiffnessRatePerS + 1e-9) {
    stand.child("stiffness_ramp_s")
        .fail(fmt::format("ramping to {} in {} s is faster than safety.stiffness_rate_per_s = {}",
                          maxStiffness, c.stand.stiffnessRampS, c.safety.stiffnessRatePerS));
  }
  return c;
}

}  // namespace naokick::motion

#include "naokick/motion/motion_config.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "naokick/config/yaml_reader.hpp"
#include "naokick/model/stand_posture.hpp"
#include "naokick/motion/sit_down_path.hpp"
#include "number_fields.hpp"
#include "safety_config.hpp"

namespace naokick::motion {
namespace {

using config::YamlNode;
using lola::Joint;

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

StandConfig loadStand(const model::Robot& robot, const YamlNode& stand) {
  StandConfig c;
  c.postureRad = robot.standRad;
  c.durationS = stand.number("duration_s", 0.5, 30.0);
  c.stiffnessRampS = stand.number("stiffness_ramp_s", 0.05, 10.0);
  c.stiffness = groupStiffness(stand.child("stiffness"));
  return c;
}

SitConfig loadSit(const model::Robot& robot, const JointAngles& standRad, const YamlNode& sit) {
  SitConfig c;
  const model::RobotModel& m = robot.model;
  const JointAngles sitUpper = model::readUpperBody(sit, "upper_body_rad", robot.limits);
  const YamlNode crouch = sit.child("crouch");
  c.crouch.hipHeightM = crouch.number("hip_height_m", m.footHeightM, m.stand.hipHeightM);
  c.crouch.feetApartM = m.stand.feetApartM;
  c.crouch.torsoPitchRad = crouch.number("torso_pitch_rad", -0.5, 1.0);
  c.crouch.comForwardM = crouch.number("com_forward_m", -0.05, 0.05);
  const int waypoints = sit.integer("waypoints", 1, 50);
  c.waypointsRad = sitDownWaypoints(m, robot.limits, standRad, sitUpper, c.crouch, waypoints,
                                    "motion.yaml: sit.crouch");
  c.postureRad = c.waypointsRad.back();
  c.durationS = sit.number("duration_s", 0.5, 30.0);
  c.stiffnessReleaseS = sit.number("stiffness_release_s", 0.05, 10.0);
  return c;
}

SafetyConfig loadSafety(const YamlNode& safety) {
  using C = SafetyConfig;
  C c;
  readNumbers(safety, c,
              {{"speed_fraction", &C::speedFraction, 0.05, 1.0},
               {"stiffness_rate_per_s", &C::stiffnessRatePerS, 0.1, 100.0}});
  c.lostFramesLimp = safety.integer("lost_frames_limp", 1, 10000);
  return c;
}

BalanceConfig loadBalance(const YamlNode& bal) {
  using C = BalanceConfig;
  C c;
  c.enabled = bal.boolean("enabled");
  readNumbers(bal, c,
              {{"roll_gain", &C::rollGain, 0.0, 10.0},
               {"roll_rate_gain_s", &C::rollRateGainS, 0.0, 1.0},
               {"pitch_gain", &C::pitchGain, 0.0, 10.0},
               {"pitch_rate_gain_s", &C::pitchRateGainS, 0.0, 1.0},
               {"roll_hip_share", &C::rollHipShare, 0.0, 1.0},
               {"pitch_hip_share", &C::pitchHipShare, 0.0, 1.0},
               {"max_correction_rad", &C::maxCorrectionRad, 0.0, 0.3},
               {"release_per_frame", &C::releasePerFrame, 0.01, 1.0},
               {"cop_dead_band_m", &C::copDeadBandM, 0.0, 0.04},
               {"cop_pitch_gain_rad_per_m", &C::copPitchGainRadPerM, 0.0, 50.0},
               {"cop_roll_gain_rad_per_m", &C::copRollGainRadPerM, 0.0, 50.0},
               {"cop_min_load_kg", &C::copMinLoadKg, 0.1, 10.0}});
  return c;
}

std::array<bool, 5> sagJoints(const YamlNode& list) {
  if (!list.node().IsSequence()) list.fail("must be a list of joint names");
  std::array<bool, 5> joints{};
  for (const YAML::Node& n : list.node()) {
    if (!n.IsScalar()) list.fail("has an entry that is not a joint name (a list or a map)");
    const std::string name = n.Scalar();
    const auto it = std::find(kSagJointNames.begin(), kSagJointNames.end(), name);
    if (it == kSagJointNames.end()) {
      list.fail(
          fmt::format("'{}' is not one of HipRoll, HipPitch, KneePitch, AnklePitch, "
                      "AnkleRoll (HipYawPitch is shared by both legs)",
                      name));
    }
    joints[static_cast<std::size_t>(it - kSagJointNames.begin())] = true;
  }
  return joints;
}

SagConfig loadSag(const YamlNode& sag) {
  SagConfig c;
  c.enabled = sag.boolean("enabled");
  c.latencyFrames = sag.integer("latency_frames", 1, 7);
  const double latency = c.latencyFrames;
  c.gainPerFrame = sag.number("gain_per_frame", 0.0, 1.0);
  // An integral that sees its own effect L frames late, c += g·(sag − c[L frames ago]), is
  // stable only below g = 2·sin(π / (2·(2L + 1))): 0.445 at L = 3.
  const double stableBelow = 2.0 * std::sin(std::numbers::pi / (2.0 * (2.0 * latency + 1.0)));
  if (c.gainPerFrame >= stableBelow) {
    sag.child("gain_per_frame")
        .fail(fmt::format("{} oscillates with latency_frames = {}: keep it below {:.3f}",
                          c.gainPerFrame, c.latencyFrames, stableBelow));
  }
  c.maxCorrectionRad = sag.number("max_correction_rad", 0.0, 0.1);
  c.releasePerFrame = sag.number("release_per_frame", 0.0, 1.0);
  c.joints = sagJoints(sag.child("joints"));
  return c;
}

}  // namespace

MotionConfig loadMotionConfig(const model::Robot& robot, const config::ConfigDir& configDir) {
  const YamlNode root = configDir.load("motion.yaml");
  MotionConfig c;
  const YamlNode stand = root.child("stand");
  root.refuseMoved("realtime", "realtime.yaml");
  stand.refuseMoved("upper_body_rad", "nao_v6.yaml: stand.upper_body_rad");
  c.stand = loadStand(robot, stand);
  c.sit = loadSit(robot, c.stand.postureRad, root.child("sit"));
  c.safety = loadSafety(root.child("safety"));
  c.balance = loadBalance(root.child("balance"));
  c.sag = loadSag(root.child("sag"));
  c.plausibility = loadPlausibility(root.child("plausibility"));
  c.deadline = loadDeadline(root.child("deadline"));
  c.robotLimits = loadRobotLimits(root.child("robot_limits"));
  c.fall = loadFall(root.child("fall"), robot.limits);
  c.servoLeadS = root.child("servo_lead").number("lead_s", 0.0, 0.1);
  // The stiffness ramps must be possible within the safety filter's stiffness rate.
  const double maxStiffness = *std::max_element(c.stand.stiffness.begin(), c.stand.stiffness.end());
  if (maxStiffness / c.stand.stiffnessRampS > c.safety.stiffnessRatePerS + 1e-9) {
    stand.child("stiffness_ramp_s")
        .fail(fmt::format("ramping to {} in {} s is faster than safety.stiffness_rate_per_s = {}",
                          maxStiffness, c.stand.stiffnessRampS, c.safety.stiffnessRatePerS));
  }
  root.refuseUnread();
  return c;
}

}  // namespace naokick::motion

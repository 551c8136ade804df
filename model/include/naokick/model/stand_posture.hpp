#pragma once
// The stand posture, computed by leg IK from the readable stand numbers in nao_v6.yaml.

#include <string>

#include "naokick/config/yaml_reader.hpp"
#include "naokick/model/forward_kinematics.hpp"
#include "naokick/model/joint_limits.hpp"
#include "naokick/model/robot_model.hpp"

namespace naokick::model {

/// Arms hanging at the sides (ShoulderPitch π/2, elbows as straight as their limits allow),
/// head straight, legs zero; every value inside `limits`. Not real-time safe (not needed).
JointAngles armsHangingUpperBody(const model::JointLimits& limits);

/// The 11 leg joints for model.stand: hips hipHeightM above flat ground, soles flat, yaw 0 and
/// feetApartM apart, torso pitched by torsoPitchRad, and the torso shifted forward/back until
/// the whole-body CoM is comForwardM ahead of the centre of the feet (the soles' outline
/// centre). The CoM depends on the arms and head, so they are taken from `upperBodyRad`
/// (its leg entries are ignored and overwritten); the result has them copied through.
/// Throws config::ConfigError if the stand numbers are not reachable. Not real-time safe
/// (a short fixed-point search on the torso offset, each step closed-form IK).
JointAngles standPosture(const RobotModel& model, const model::JointLimits& limits,
                         const JointAngles& upperBodyRad);

/// The same for any StandNumbers (the sit-down's crouch poses): hips `n.hipHeightM` above the
/// ground, torso pitched by `n.torsoPitchRad`, CoM `n.comForwardM` ahead of the centre of the
/// feet. `where` names the numbers' source in the ConfigError thrown if they are unreachable
/// (e.g. "motion.yaml: sit: crouch_hip_height_m 0.15"). Not real-time safe.
JointAngles postureWithComOverFeet(const RobotModel& model, const model::JointLimits& limits,
                                   const JointAngles& upperBodyRad, const StandNumbers& n,
                                   const std::string& where);

/// The head, arm and hand joints of a posture (a map of all 14 joint names, say nao_v6.yaml's
/// `stand.upper_body_rad`), each inside `limits`; the legs are left 0 (they come from the IK).
/// Throws config::ConfigError naming the file and key: a leg joint, an unknown or missing
/// joint, a value outside its limits. Not real-time safe.
JointAngles readUpperBody(const config::YamlNode& section, const std::string& key,
                          const JointLimits& limits);

/// standPosture with armsHangingUpperBody(limits). Not real-time safe.
JointAngles standPosture(const RobotModel& model, const model::JointLimits& limits);

}  // namespace naokick::model

#pragma once
// The kick is commanded ahead of its plan. The NAO's position servos follow a moving command
// late: the motor board's loop needs an error to give torque, and a fast swing leaves its joints
// tens of milliradians behind (the kick's RHipPitch 0.04–0.08 rad at contact in the physics
// body, docs/kick.md). So each joint's command is its planned angle plus lead × its planned
// speed (central differences, one-sided at the ends), kept inside the joint's limits and, tick
// to tick, under the speed it may move (where that cuts the lead, the command catches up as the
// plan slows). The first and the last pose are the plan's: the kick joins the stand exactly.
// The lead is a calibration of the module to its body (motion.yaml `servo_lead`), measured in
// the physics body; on a robot, calibrate it on yours.

#include <cstddef>
#include <vector>

#include "naokick/model/joint_angles.hpp"
#include "naokick/model/joint_limits.hpp"

namespace naokick::kick {

struct LedPoses {
  std::vector<model::JointAngles> commands;  // one per planned pose
  std::size_t speedCutTicks = 0;             // ticks where the speed limit cut a joint's lead
};

/// The commands for `planned` (one pose per 12 ms), led by `leadS` seconds. A joint may move
/// speedFraction × its no-load speed per tick. Not real-time safe (allocates).
LedPoses leadForServos(const std::vector<model::JointAngles>& planned,
                       const model::JointLimits& limits, double speedFraction, double leadS);

}  // namespace naokick::kick

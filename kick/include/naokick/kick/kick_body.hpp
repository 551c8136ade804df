#pragma once
// What the planner needs of the robot: its body, the stand the kick starts from and ends on,
// how fast a joint may move and how far ahead its servos are commanded. The caller builds it
// from the robot and the tick's settings (motion.yaml's stand, safety.speed_fraction and
// servo_lead), so the planner knows nothing of the tick.

#include "naokick/model/joint_angles.hpp"
#include "naokick/model/robot.hpp"

namespace naokick::kick {

struct KickBody {
  const model::Robot& robot;
  model::JointAngles standRad;  // a kick starts and ends here, so that it joins the stand
  double speedFraction = 0.0;   // of each joint's no-load speed, per tick at most
  double servoLeadS = 0.0;      // the commands lead the plan by this (servo_lead.hpp)
};

}  // namespace naokick::kick

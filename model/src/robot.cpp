#include "naokick/model/robot.hpp"

#include "naokick/model/stand_posture.hpp"

namespace naokick::model {

Robot loadRobot(const config::ConfigDir& configDir) {
  const config::YamlNode body = configDir.load("nao_v6.yaml");
  Robot r{readRobotModel(body), readJointLimits(configDir.load("joints.yaml")), {}};
  const JointAngles upper = readUpperBody(body.child("stand"), "upper_body_rad", r.limits);
  body.refuseUnread();  // both readers of nao_v6.yaml have run
  r.standRad = standPosture(r.model, r.limits, upper);
  return r;
}

}  // namespace naokick::model

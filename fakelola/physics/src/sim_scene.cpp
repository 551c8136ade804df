#include "naokick/physics/sim_scene.hpp"

#include "naokick/motion/kinematics/center_of_mass.hpp"
#include "naokick/motion/kinematics/stand_posture.hpp"
#include "naokick/physics/nao_mjcf.hpp"

namespace naokick::physics {

SimScene loadSimScene(const std::filesystem::path& configDir) {
  SimScene s;
  s.robot = motion::kinematics::loadRobotModel(configDir / "nao_v6.yaml");
  s.limits = config::loadJointLimits(configDir / "joints.yaml");
  s.physics = loadPhysicsConfig(configDir / "physics.yaml");
  s.kick = kick::loadKickConfig(configDir / "kick.yaml");
  s.stand.jointsRad = motion::kinematics::standPosture(s.robot, s.limits);
  // {R} in the torso frame, inverted: the torso in {R}, which is the world.
  s.stand.torsoInWorld =
      motion::kinematics::robotFrameInTorso(s.robot, s.stand.jointsRad).inverse();
  s.mjcf = naoMjcf({s.robot, s.limits, s.physics, s.kick.contour});
  return s;
}

}  // namespace naokick::physics

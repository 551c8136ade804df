#include "naokick/physics/sim_scene.hpp"

#include "naokick/model/center_of_mass.hpp"
#include "naokick/model/stand_posture.hpp"
#include "naokick/physics/nao_mjcf.hpp"

namespace naokick::physics {

SimScene loadSimScene(const std::filesystem::path& configDir) {
  SimScene s;
  s.robot = model::loadRobotModel(configDir / "nao_v6.yaml");
  s.limits = model::loadJointLimits(configDir / "joints.yaml");
  s.physics = loadPhysicsConfig(configDir / "physics.yaml");
  s.stand.jointsRad = model::standPosture(s.robot, s.limits);
  // {R} in the torso frame, inverted: the torso in {R}, which is the world.
  s.stand.torsoInWorld = model::robotFrameInTorso(s.robot, s.stand.jointsRad).inverse();
  s.mjcf = naoMjcf({s.robot, s.limits, s.physics, s.robot.footFront.contour});
  return s;
}

}  // namespace naokick::physics

#include "naokick/app/naokick_config.hpp"

namespace naokick::app {

std::unique_ptr<NaokickConfig> loadNaokickConfig(const config::ConfigDir& dir) {
  model::Robot robot = model::loadRobot(dir);
  motion::MotionConfig motion = motion::loadMotionConfig(robot, dir);
  const config::YamlNode camera = dir.load("camera.yaml");
  auto config = std::make_unique<NaokickConfig>(NaokickConfig{
      dir,
      std::move(robot),
      std::move(motion),
      readRealtimeConfig(dir.load("realtime.yaml")),
      kick::readKickConfig(dir.load("kick.yaml")),
      vision::readCameraConfig(camera),
      vision::readCaptureSettings(camera),
      vision::readDmsConfig(dir.load("dms.yaml"), dir),
      walk::readWalkConfig(dir.load("walk.yaml")),
  });
  camera.refuseUnread();  // both readers of camera.yaml have run
  return config;
}

void lookAtTheBall(NaokickConfig& config) {
  if (const auto head = config.dms.ballLookHeadPose()) {
    config.motion.stand.postureRad[lola::index(lola::Joint::HeadYaw)] = head->yawRad;
    config.motion.stand.postureRad[lola::index(lola::Joint::HeadPitch)] = head->pitchRad;
  }
}

}  // namespace naokick::app

#pragma once
// Everything naokick reads from config/, loaded once and checked together before any stiffness
// is set: the robot's body, the tick's settings, the real-time set-up, the kick, the cameras,
// the DMS and the walk — each with this robot's overrides (config::ConfigDir) layered over the
// defaults.

#include <memory>

#include "naokick/app/realtime_config.hpp"
#include "naokick/config/config_dir.hpp"
#include "naokick/kick/kick_body.hpp"
#include "naokick/kick/kick_config.hpp"
#include "naokick/model/robot.hpp"
#include "naokick/motion/motion_config.hpp"
#include "naokick/vision/camera_model.hpp"
#include "naokick/vision/capture_settings.hpp"
#include "naokick/vision/dms_config.hpp"
#include "naokick/walk/walk_config.hpp"
#include "naokick/walk/walk_plan.hpp"

namespace naokick::app {

struct NaokickConfig {
  config::ConfigDir dir;
  model::Robot robot;
  motion::MotionConfig motion;
  RealtimeConfig realtime;
  kick::KickConfig kick;
  vision::CameraConfig cameras;
  vision::CaptureSettings capture;
  vision::DmsConfig dms;
  walk::WalkConfig walk;

  /// What the kick planner needs of the robot: the body, the stand it starts from, the speed.
  kick::KickBody kickBody() const {
    return {robot, motion.stand.postureRad, motion.safety.speedFraction, motion.servoLeadS};
  }
  /// … and the walk planner: the same body, stand and speed.
  walk::WalkBody walkBody() const {
    return {robot, motion.stand.postureRad, motion.safety.speedFraction};
  }
};

/// Loads and checks every file; throws config::ConfigError naming the file and key at fault.
/// Held by pointer: the motion module keeps references into it. Not real-time safe.
std::unique_ptr<NaokickConfig> loadNaokickConfig(const config::ConfigDir& dir);

/// --auto: the stand's head at the pose the ball's DMS network was trained for (a head-pose
/// network leaves the head straight).
void lookAtTheBall(NaokickConfig& config);

}  // namespace naokick::app

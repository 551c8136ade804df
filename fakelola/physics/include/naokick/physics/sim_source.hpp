#pragma once
// fakelola --sim: sensor frames from the MuJoCo body. Each frame: the command as it stood
// `command_delay_frames` ago drives the servos for one 12 ms frame, then the joints, IMU, FSRs
// and chest button are read into the same 896-byte frame LoLA sends. The ball's path is
// tracked for the kick's outcome, the torso's tilt for a fall, the torso's path and the feet's
// slips for a walk; pushes (push.hpp) act on the torso and are recorded.
//
// The body starts standing on the stand posture, held still (not simulated) until every leg
// joint's delayed stiffness reaches release_stiffness: a person setting the robot down.
// Real-time safe per frame once constructed.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "naokick/fakelola/ball_track.hpp"
#include "naokick/fakelola/chest_presses.hpp"
#include "naokick/fakelola/command_delay.hpp"
#include "naokick/fakelola/sensor_source.hpp"
#include "naokick/lola/encode.hpp"
#include "naokick/model/robot_model.hpp"
#include "naokick/physics/foot_slips.hpp"
#include "naokick/physics/push.hpp"
#include "naokick/physics/sim_body.hpp"
#include "naokick/physics/sim_scene.hpp"
#include "naokick/physics/torso_track.hpp"

namespace naokick::physics {

struct SimOutcome {
  bool released = false;
  double releasedAtS = -1.0;
  bool fell = false;
  double fellAtS = -1.0;
  double maxTiltDeg = 0.0;
  double simulatedS = 0.0;
  fakelola::BallOutcome ball;
  BallImpact impact;  // the feet's impulse on the ball
  // The support foot (the one that did not meet the ball) from the release to the last frame:
  // its turn about the vertical (yaw, deg, + to the left) and how far its sole slid on the
  // ground (m). NaN without a foot–ball contact.
  double supportTurnDeg = fakelola::kBallTrackNaN;
  double supportSlideM = fakelola::kBallTrackNaN;
  // fakelola --target: the kick's target in {R}; the JSON then says how far it was from the
  // ball's rest, whether the roll got that far and how far from it the ball ended.
  std::optional<Eigen::Vector2d> targetM;
  // After the client went away (runWithoutClient; fell, fellAtS and maxTiltDeg above are of
  // the time before): how long, a fall, the largest tilt.
  double withoutClientS = 0.0;
  bool fellWithoutClient = false;
  double fellWithoutClientAtS = -1.0;
  double maxTiltWithoutClientDeg = 0.0;
  // The torso from the release to the client's last frame (a walk's record).
  TorsoTrack torso;
  // The feet's slips over the same time (a walk's record too).
  FootSlips slips{0.0};
  // Every push asked for, with how long it acted.
  std::vector<Push> pushes;
};

nlohmann::json toJson(const SimOutcome& o);
/// A few lines for the terminal.
std::string toText(const SimOutcome& o);

class SimSource final : public fakelola::SensorSource {
 public:
  SimSource(const SimScene& scene, const Eigen::Vector2d& ballXyM, fakelola::ChestPresses presses);

  std::span<const char> nextFrame(std::uint64_t frame) override;
  void command(const lola::ActuatorFrame& reply, std::uint16_t keyMask) override;
  lola::JointArray<float> measuredPosition() const override { return frame_.position; }
  void nameRobot(std::string_view bodyId, std::string_view headId) override {
    frame_.robotConfig[0].assign(bodyId);
    frame_.robotConfig[2].assign(headId);
  }

  SimOutcome outcome() const;
  /// The kick's target in {R}, for the outcome (fakelola --target).
  void setTarget(const Eigen::Vector2d& targetM) { targetM_ = targetM; }
  /// Goes on simulating `seconds` after the client has gone, the last command held: LoLA
  /// keeps a departed client's last positions and stiffnesses (it does not make the robot
  /// safe itself), so what the body does then is what the module left it in.
  void runWithoutClient(double seconds);
  /// Pushes the torso (push.hpp: on the frame clock, whole physics steps). Call before the run.
  void addPush(const Push& push) { pushes_.add(push); }
  /// Keeps one row a frame (time, torso, both ankles, ball, CoM, tilt) in a buffer reserved
  /// here for `maxFrames`, for writeTrace(). Call before the run.
  void keepTrace(std::size_t maxFrames);
  /// The trace as CSV. False if the file cannot be written.
  bool writeTrace(const std::string& path) const;
  const SimBody& body() const { return body_; }
  const lola::SensorFrame& lastFrame() const { return frame_; }

 private:
  bool legsStiff(const fakelola::JointCommand& c) const;
  void stepBody(std::uint64_t frame, const fakelola::JointCommand& cmd);
  Eigen::Isometry3d soleInWorld(bool left) const;
  void setSupportFoot(SimOutcome& o) const;
  void addTraceRow(double timeS, const Eigen::Vector3d& ball, const fakelola::JointCommand& cmd);

  SimBody body_;
  PhysicsConfig physics_;
  fakelola::ChestPresses presses_;
  fakelola::BallTrack ballTrack_;
  fakelola::CommandDelay delay_;
  bool released_ = false;
  double releasedAtS_ = -1.0;
  std::array<Eigen::Isometry3d, 2> soleAtRelease_{};  // left, right: the sole frames
  bool fell_ = false;
  double fellAtS_ = -1.0;
  double maxTiltRad_ = 0.0;
  TorsoTrack torso_;             // while the client runs
  std::uint64_t nextFrame_ = 0;  // the frame after the last one made
  bool withoutClient_ = false;   // runWithoutClient() has begun
  PushSchedule pushes_;
  std::vector<Eigen::Vector2d> stepPushN_;  // this frame's push, one a physics step
  FootSlips slips_;                         // while the client runs
  double withoutClientS_ = 0.0;
  bool fellWithoutClient_ = false;
  double fellWithoutClientAtS_ = -1.0;
  double maxTiltWithoutClientRad_ = 0.0;
  lola::SensorFrame frame_;
  lola::FrameBuffer buffer_;
  struct TraceRow {
    double t;
    Eigen::Vector3d torso, torsoRpy, lAnkle, rAnkle, ball, com;
    double tilt;
    double lLoadKg, rLoadKg;
    std::array<float, 11> legErrorRad;  // measured − effective command, LHipYawPitch … RAnkleRoll
    Eigen::Vector2d lFootTilt, rFootTilt;  // roll, pitch of each AnkleRoll frame
    Eigen::Vector3d planComInLSole;        // of the commanded joints, by the kinematics
    Eigen::Vector3d simComInLSole;         // of the body
    Eigen::Vector4d planRSoleInLSole;      // x, y, z, yaw of the right sole: commanded joints
    Eigen::Vector4d simRSoleInLSole;       // the same, of the body
    double lFootYaw;                       // the left AnkleRoll frame's yaw in the world
  };
  std::vector<TraceRow> trace_;
  std::size_t traceCapacity_ = 0;
  model::RobotModel robot_;
  std::optional<Eigen::Vector2d> targetM_;
};

}  // namespace naokick::physics

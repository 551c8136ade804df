#pragma once
// `naokick --kick-ball X,Y --approach`: a ball out of the kick's reach is walked to, then kicked.
// The stance: facing the target from the ball, the ball on the right leg's Table II spot (a
// straight kick from there). A far stance is walked to in legs (turn on the spot toward it, walk
// to 5 cm short of it, then the rest); the kick is planned once the ball is within 2 cm of the
// spot and the target within 5° of straight ahead. Each time the robot stands again after a
// walk, a planning thread of its own moves the ball and the target into the robot's new frame
// and decides the next leg, up to kMaxWalks walks. The target goes by the odometry; the ball by
// the DMS when a bottom camera (--images or --camera) sees it in a frame grabbed once the robot
// stood still, else by the odometry too (dead reckoning). What it plans reaches the loop through
// an atomic pointer, as --auto's plan does.

#include <atomic>
#include <memory>
#include <nlohmann/json.hpp>
#include <thread>
#include <vector>

#include "naokick/app/auto_kick.hpp"
#include "naokick/app/naokick_config.hpp"
#include "naokick/kick/kick_request.hpp"
#include "naokick/motion/motion_module.hpp"
#include "naokick/vision/latest_mailbox.hpp"
#include "naokick/walk/leg_odometry.hpp"
#include "naokick/walk/walk_plan.hpp"

namespace naokick::app {

/// What the loop tells the planner once the robot stands still after a play.
struct ApproachAsk {
  walk::GroundPose torsoMoved;   // since the first walk began, by the odometry
  std::int64_t settledAtNs = 0;  // steady clock: a camera frame after this sees it standing
  double headYawRad = 0.0;       // the measured head, for the DMS
  double headPitchRad = 0.0;
};

class Approach {
 public:
  /// Plans the first walk to the stance for `request` (ball and target in {R}). With a bottom
  /// camera in `camera` (device or images), the ball is measured again before each leg. Keeps a
  /// reference to `config`: it must outlive this. Not real-time safe.
  Approach(const NaokickConfig& config, const kick::KickRequest& request,
           const AutoKickOptions& camera);
  ~Approach();  // stops and joins the planning thread
  Approach(const Approach&) = delete;
  Approach& operator=(const Approach&) = delete;

  /// The first walk, to play first; null when it was refused (its message in summary()).
  const model::JointTrajectory* walk() const { return firstWalk_; }
  /// Starts the planning thread; stop() stops and joins it (before summary()).
  void start();
  void stop();

  /// Real-time: after every tick. Notes the odometry when the first walk starts; whenever the
  /// robot has stood for kSettleS after what it last played, asks the planner what next (with
  /// the torso's move since then); hands what comes back to the next tick.
  void afterTick(const lola::SensorFrame& sensors, motion::State state,
                 std::uint64_t playsCompleted, const walk::OdometryEstimate& odometry,
                 motion::Requests& nextTick) noexcept;
  /// Real-time: the kick has been played, or the approach gave up.
  bool done(std::uint64_t playsCompleted) const noexcept;

  /// After stop(): every walk and the kick, with where the odometry put the ball each time.
  nlohmann::json summary() const;

  static constexpr double kSettleS = 0.5;
  static constexpr int kMaxWalks = 6;
  /// How long the planner waits for a camera frame of the standing robot (wall clock).
  static constexpr double kFrameWaitS = 0.5;

 private:
  void run(std::stop_token stop);
  /// The planner's step: the kick from here, or another walk, or giving up.
  void next(const ApproachAsk& ask, const std::stop_token& stop);
  /// The ball and target in {R} now: the odometry's, the ball the camera's when it sees it.
  kick::KickRequest whereNow(const ApproachAsk& ask, const std::stop_token& stop);
  void handOver(std::unique_ptr<model::JointTrajectory> t, bool isKick);

  struct Camera;
  const NaokickConfig& config_;
  kick::KickRequest request_;       // in the frame the first walk began in (the ball re-measured)
  std::unique_ptr<Camera> camera_;  // null: dead reckoning
  // The planner's (read by summary() after the thread stopped).
  std::vector<std::unique_ptr<model::JointTrajectory>> owned_;
  nlohmann::json attempts_ = nlohmann::json::array();
  int walks_ = 0;
  const model::JointTrajectory* firstWalk_ = nullptr;
  // Between the two threads.
  vision::LatestMailbox<ApproachAsk> asks_;  // loop → planner
  std::atomic<const model::JointTrajectory*> handover_{nullptr};
  std::atomic<bool> handoverIsKick_{false};
  std::atomic<bool> gaveUp_{false};
  // The loop's own.
  walk::GroundPose odometryAtStart_;
  bool walkStarted_ = false;
  bool asked_ = false;
  bool kickHanded_ = false;
  std::uint64_t handed_ = 1;  // plays handed to the loop (the first walk)
  std::uint64_t ticks_ = 0;
  std::uint64_t standingTicks_ = 0;
  std::atomic<std::uint64_t> kickAtTick_{0};
  std::jthread thread_;
};

/// The stance in {R} from which the robot faces the target from the ball, the ball `backM`
/// beyond the right leg's Table II spot.
walk::GroundPose stanceFor(const kick::KickRequest& request, double backM);

/// What the approach does next from where the ball and target are now (in {R}): kick, or walk.
struct ApproachLeg {
  enum class Kind : std::uint8_t { Kick, Walk };
  Kind kind = Kind::Kick;
  walk::GroundPose walkTo;  // with Walk: the walk-to, in {R}
};
ApproachLeg nextLeg(const kick::KickRequest& here);

/// The ground pose of {R} (the midpoint of the soles) after a walk in {R} before it, from the
/// torso's move `torsoMoved` (in its start frame) and the torso's place over {R} at the stand.
walk::GroundPose frameMoved(const walk::GroundPose& torsoMoved, const walk::GroundPose& torsoInR);

}  // namespace naokick::app

#pragma once
// The NAO v6 in MuJoCo: the scene of nao_mjcf.hpp, put down standing in {R} (the world frame
// is the paper's robot frame of the stand: on the ground between the feet, x forward), the
// servos of servo.hpp applied at every physics step, and the sensors LoLA reports read back.
// Real-time safe after construction: mj_step works in mjData's preallocated stack.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <optional>
#include <span>
#include <string>

#include "naokick/lola/joints.hpp"
#include "naokick/model/joint_limits.hpp"
#include "naokick/model/robot_model.hpp"
#include "naokick/physics/physics_config.hpp"
#include "naokick/physics/servo.hpp"

struct mjModel_;
struct mjData_;

namespace naokick::physics {

struct BodyPose {
  lola::JointArray<double> jointsRad{};  // the 25 LoLA joints (hands ignored)
  Eigen::Isometry3d torsoInWorld = Eigen::Isometry3d::Identity();
};

/// What the robot's feet did to the ball: the impulse of every foot–ball contact, summed over
/// the physics steps (world frame). It splits the ball's direction error into where the foot met
/// the ball (the normal) and what the sweep's friction added (the rest of the impulse).
struct BallImpact {
  Eigen::Vector3d impulseNs = Eigen::Vector3d::Zero();        // normal and friction
  Eigen::Vector3d normalImpulseNs = Eigen::Vector3d::Zero();  // the normal part alone
  double firstS = -1.0;  // the first step with a foot–ball force; −1 if none
  double lastS = -1.0;   // the last
  // Which foot met the ball first (the other is the support foot); meaningless without a
  // contact.
  bool leftFoot = false;
  // The speed over ground of the kicking foot's point that first met the ball, at that step.
  double footSpeedMps = 0.0;
  // The ball's largest speed over ground from the first contact until one LoLA frame after the
  // last: its speed right after the impact (the roll only slows it after that).
  double ballSpeedAfterMps = 0.0;
};

struct SoleContact {
  double normalN = 0.0;
  Eigen::Vector3d copInWorldM = Eigen::Vector3d::Zero();
};

class SimBody {
 public:
  /// Loads `mjcf`; throws std::runtime_error with MuJoCo's message if it does not compile. The
  /// servos' stall torques are the motors' (nao_v6.yaml), the mjcf's armatures theirs too.
  SimBody(const std::string& mjcf, const PhysicsConfig& physics, const model::JointLimits& limits,
          const model::Motors& motors);
  ~SimBody();
  SimBody(const SimBody&) = delete;
  SimBody& operator=(const SimBody&) = delete;

  /// Puts the body at `pose` at rest and the ball at (x, y) on the ground, time 0. Throws
  /// std::invalid_argument when the ball would be inside the robot (a foot), naming the part
  /// and by how much: MuJoCo would fire it out of the foot at metres a second.
  void reset(const BodyPose& pose, const Eigen::Vector2d& ballXyM);

  /// The servo targets and stiffness now in force (after LoLA's delay).
  void setServoCommand(const lola::JointArray<float>& positionRad,
                       const lola::JointArray<float>& stiffness);
  /// Advances one 12 ms LoLA frame. `torsoPushN`: none, or one horizontal force (world frame,
  /// N, at the torso's CoM) for each of the frame's physics steps: a push, to test what the
  /// module does with it. Throws std::invalid_argument for another count.
  void stepFrame(std::span<const Eigen::Vector2d> torsoPushN = {});

  double timeS() const;
  /// Joint angles (hands: the commanded value; the model has no hands).
  lola::JointArray<float> jointPositions() const;
  /// As LoLA reports them: gravity in the torso frame when still (upright z ≈ −9.81).
  Eigen::Vector3f accelerometer() const;
  /// rad/s in the torso frame: the last physics step's, or with physics.yaml's
  /// imu.gyro_frame_mean the mean over the frame's steps.
  Eigen::Vector3f gyroscope() const;
  /// Torso roll (about x) and pitch (about y, + leaning forward), rad.
  Eigen::Vector2f torsoAngles() const;
  /// The angle between the torso's z axis and the vertical, rad.
  double torsoTiltRad() const;
  /// Sole load (kg) at the 8 FSRs: LFoot FL, FR, RL, RR, then RFoot.
  std::array<float, 8> fsr(const model::FsrLayout& layout) const;
  /// One sole's contact with the floor at the last physics step: the normal force and where it
  /// acts (the centre of pressure, world frame; the sole box's centre when nothing touches).
  SoleContact soleContact(bool left) const;
  Eigen::Vector3d ballPositionM() const;
  Eigen::Vector3d ballVelocityMps() const;
  /// Sets the ball rolling without slipping at `velocityMps` over ground (its spin to match),
  /// for tests of the roll. Call after reset(), before stepping.
  void setBallRolling(const Eigen::Vector2d& velocityMps);
  /// Since the last reset().
  const BallImpact& ballImpact() const { return impact_; }
  /// The contact normal of the deepest foot–ball contact now, from the foot into the ball
  /// (world frame); none if no foot touches the ball. What MuJoCo's collision gives for the
  /// foot's front mesh, to hold against the planner's contour.
  std::optional<Eigen::Vector3d> footBallNormal() const;
  Eigen::Isometry3d torsoInWorld() const;
  /// The AnkleRoll frame of one foot (the kinematics' last leg frame), world frame.
  Eigen::Isometry3d footInWorld(bool left) const;

  double totalMassKg() const;
  /// The whole-body CoM (ball excluded), world frame.
  Eigen::Vector3d comInWorldM() const;

  /// Writes the compiled model as MJCF (for MuJoCo's viewer). False on failure.
  bool saveXml(const std::string& path) const;

 private:
  Eigen::Isometry3d bodyInWorld(int body) const;
  void addBallImpact();
  /// The speed over ground of `body`'s material point at world point p.
  double pointSpeedMps(int body, const double* p) const;

  mjModel_* model_ = nullptr;
  mjData_* data_ = nullptr;
  PhysicsConfig physics_;
  model::JointLimits limits_;
  // Per LoLA joint: MuJoCo joint id (−1 for the hands), its qpos and dof addresses.
  std::array<int, lola::kJointCount> jointId_{};
  std::array<int, lola::kJointCount> qposAdr_{};
  std::array<int, lola::kJointCount> dofAdr_{};
  std::array<int, lola::kJointCount> actuator_{};
  std::array<ServoParams, lola::kJointCount> servo_{};
  int rightHipYawPitchQpos_ = 0;
  int torsoBody_ = 0;
  int ballBody_ = 0;
  int ballQpos_ = 0;
  int ballDof_ = 0;
  int rootQpos_ = 0;
  int accelAdr_ = 0;
  int gyroAdr_ = 0;
  Eigen::Vector3d gyroSumRadPerS_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyroFrameMeanRadPerS_ = Eigen::Vector3d::Zero();
  int ballGeom_ = 0;
  int floorGeom_ = 0;
  int leftSoleGeom_ = 0;
  int rightSoleGeom_ = 0;
  int leftFootBody_ = 0;
  int rightFootBody_ = 0;
  lola::JointArray<float> target_{};
  lola::JointArray<float> stiffness_{};
  BallImpact impact_;
};

}  // namespace naokick::physics

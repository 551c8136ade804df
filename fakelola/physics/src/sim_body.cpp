#include "naokick/physics/sim_body.hpp"

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "naokick/fakelola/clock.hpp"
#include "naokick/model/rotation.hpp"
#include "naokick/physics/nao_mjcf.hpp"

namespace naokick::physics {

namespace {

using lola::Joint;

constexpr const char* kSceneFile = "naokick_nao_v6.xml";

int idOf(const mjModel* m, mjtObj type, const char* name) {
  const int id = mj_name2id(m, type, name);
  if (id < 0) throw std::runtime_error(fmt::format("physics model: no '{}'", name));
  return id;
}

bool isHand(Joint j) { return j == Joint::LHand || j == Joint::RHand; }

}  // namespace

SimBody::SimBody(const std::string& mjcf, const PhysicsConfig& physics,
                 const model::JointLimits& limits, const model::Motors& motors)
    : physics_(physics), limits_(limits) {
  // Compile from memory: MuJoCo's virtual file system (large: keep it off the stack).
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), kSceneFile, static_cast<int>(mjcf.size())) != 0)
    throw std::runtime_error("physics model: cannot make MuJoCo's in-memory file");
  const int file = mj_findFileVFS(vfs.get(), kSceneFile);
  std::memcpy(vfs->filedata[file], mjcf.data(), mjcf.size());
  std::array<char, 1000> error{};
  model_ = mj_loadXML(kSceneFile, vfs.get(), error.data(), static_cast<int>(error.size()));
  mj_deleteVFS(vfs.get());
  if (model_ == nullptr)
    throw std::runtime_error(fmt::format("physics model does not compile: {}", error.data()));
  data_ = mj_makeData(model_);

  for (std::size_t i = 0; i < lola::kJointCount; ++i) {
    const auto j = static_cast<Joint>(i);
    if (isHand(j)) {
      jointId_[i] = -1;
      continue;
    }
    const std::string name(lola::name(j));
    jointId_[i] = idOf(model_, mjOBJ_JOINT, name.c_str());
    qposAdr_[i] = model_->jnt_qposadr[jointId_[i]];
    dofAdr_[i] = model_->jnt_dofadr[jointId_[i]];
    actuator_[i] = idOf(model_, mjOBJ_ACTUATOR, name.c_str());
    const double stall = motors.of(j).stallTorqueNm;
    const double kp = stall * physics_.positionGainPerStall;
    servo_[i] = {kp, kp * physics_.dampingS, stall, limits_[i].speedRadPerS};
  }
  rightHipYawPitchQpos_ = model_->jnt_qposadr[idOf(model_, mjOBJ_JOINT, kRightHipYawPitchJoint)];
  torsoBody_ = idOf(model_, mjOBJ_BODY, kTorsoBody);
  ballBody_ = idOf(model_, mjOBJ_BODY, kBallBody);
  ballQpos_ = model_->jnt_qposadr[model_->body_jntadr[ballBody_]];
  ballDof_ = model_->jnt_dofadr[model_->body_jntadr[ballBody_]];
  rootQpos_ = model_->jnt_qposadr[model_->body_jntadr[torsoBody_]];
  accelAdr_ = model_->sensor_adr[idOf(model_, mjOBJ_SENSOR, kAccelerometerSensor)];
  gyroAdr_ = model_->sensor_adr[idOf(model_, mjOBJ_SENSOR, kGyroSensor)];
  ballGeom_ = idOf(model_, mjOBJ_GEOM, kBallGeom);
  floorGeom_ = idOf(model_, mjOBJ_GEOM, kFloorGeom);
  leftSoleGeom_ = idOf(model_, mjOBJ_GEOM, kLeftSoleGeom);
  rightSoleGeom_ = idOf(model_, mjOBJ_GEOM, kRightSoleGeom);
  leftFootBody_ = model_->geom_bodyid[leftSoleGeom_];
  rightFootBody_ = model_->geom_bodyid[rightSoleGeom_];
}

SimBody::~SimBody() {
  if (data_ != nullptr) mj_deleteData(data_);
  if (model_ != nullptr) mj_deleteModel(model_);
}

void SimBody::reset(const BodyPose& pose, const Eigen::Vector2d& ballXyM) {
  mj_resetData(model_, data_);
  for (std::size_t i = 0; i < lola::kJointCount; ++i) {
    target_[i] = static_cast<float>(pose.jointsRad[i]);
    stiffness_[i] = 0.0F;
    if (jointId_[i] >= 0) data_->qpos[qposAdr_[i]] = pose.jointsRad[i];
  }
  data_->qpos[rightHipYawPitchQpos_] = pose.jointsRad[lola::index(Joint::LHipYawPitch)];
  const Eigen::Vector3d p = pose.torsoInWorld.translation();
  const Eigen::Quaterniond q(pose.torsoInWorld.linear());
  mjtNum* root = data_->qpos + rootQpos_;
  root[0] = p.x();
  root[1] = p.y();
  root[2] = p.z();
  root[3] = q.w();
  root[4] = q.x();
  root[5] = q.y();
  root[6] = q.z();
  mjtNum* ball = data_->qpos + ballQpos_;
  ball[0] = ballXyM.x();
  ball[1] = ballXyM.y();
  ball[2] = physics_.ballRadiusM;
  ball[3] = 1.0;
  ball[4] = ball[5] = ball[6] = 0.0;
  impact_ = {};
  mj_forward(model_, data_);
  // A ball placed inside a foot (the paper's grid has one: (0.12, −0.05) is 14 mm into the
  // right foot's front) is not a kick: the contact solver fires it out.
  constexpr double kOverlapToleranceM = 0.0005;
  for (int i = 0; i < data_->ncon; ++i) {
    const mjContact& c = data_->contact[i];
    const int other = c.geom1 == ballGeom_ ? c.geom2 : c.geom2 == ballGeom_ ? c.geom1 : -1;
    if (other < 0 || other == floorGeom_ || c.dist > -kOverlapToleranceM) continue;
    const char* name = mj_id2name(model_, mjOBJ_GEOM, other);
    throw std::invalid_argument(fmt::format(
        "the ball at ({:.3f}, {:.3f}) is {:.1f} mm inside the robot's {}: place it clear of "
        "the feet",
        ballXyM.x(), ballXyM.y(), -c.dist * 1000.0, name != nullptr ? name : "body"));
  }
}

void SimBody::setServoCommand(const lola::JointArray<float>& positionRad,
                              const lola::JointArray<float>& stiffness) {
  target_ = positionRad;
  stiffness_ = stiffness;
}

void SimBody::stepFrame(std::span<const Eigen::Vector2d> torsoPushN) {
  const int steps = physics_.stepsPerFrame();
  if (!torsoPushN.empty() && torsoPushN.size() != static_cast<std::size_t>(steps))
    throw std::invalid_argument(
        fmt::format("a push of {} steps for a frame of {}", torsoPushN.size(), steps));
  mjtNum* push = data_->xfrc_applied + 6 * torsoBody_;  // force, then torque
  for (int k = 0; k < steps; ++k) {
    for (std::size_t i = 0; i < lola::kJointCount; ++i) {
      if (jointId_[i] < 0) continue;
      data_->ctrl[actuator_[i]] = servoTorque(servo_[i], stiffness_[i], target_[i],
                                              data_->qpos[qposAdr_[i]], data_->qvel[dofAdr_[i]]);
    }
    const Eigen::Vector2d f =
        torsoPushN.empty() ? Eigen::Vector2d::Zero() : torsoPushN[static_cast<std::size_t>(k)];
    push[0] = f.x();
    push[1] = f.y();
    push[2] = 0.0;
    mj_step(model_, data_);
    addBallImpact();
    // mj_step's sensors are of the state it started from: one sample per physics step.
    const mjtNum* g = data_->sensordata + gyroAdr_;
    gyroSumRadPerS_ += Eigen::Vector3d(g[0], g[1], g[2]);
  }
  gyroFrameMeanRadPerS_ = gyroSumRadPerS_ / steps;
  gyroSumRadPerS_.setZero();
}

std::optional<Eigen::Vector3d> SimBody::footBallNormal() const {
  std::optional<Eigen::Vector3d> normal;
  double deepest = 0.0;
  for (int c = 0; c < data_->ncon; ++c) {
    const mjContact& con = data_->contact[c];
    if (con.geom1 != ballGeom_ && con.geom2 != ballGeom_) continue;
    if (con.geom1 == floorGeom_ || con.geom2 == floorGeom_) continue;
    if (normal && con.dist >= deepest) continue;
    // con.frame's first row points from geom1 to geom2.
    const double sign = con.geom1 == ballGeom_ ? -1.0 : 1.0;
    normal = sign * Eigen::Vector3d(con.frame[0], con.frame[1], con.frame[2]);
    deepest = con.dist;
  }
  return normal;
}

void SimBody::addBallImpact() {
  // mj_step leaves the contacts and forces it integrated this step.
  for (int c = 0; c < data_->ncon; ++c) {
    const mjContact& con = data_->contact[c];
    if (con.geom1 != ballGeom_ && con.geom2 != ballGeom_) continue;
    if (con.geom1 == floorGeom_ || con.geom2 == floorGeom_) continue;
    mjtNum f[6];
    mj_contactForce(model_, data_, c, f);
    // f is in the contact frame (rows of con.frame, the normal first, from geom1 to geom2), and
    // it acts on geom2: on the ball it is the reverse when the ball is geom2.
    const double sign = con.geom1 == ballGeom_ ? -1.0 : 1.0;
    Eigen::Vector3d normal{con.frame[0], con.frame[1], con.frame[2]};
    Eigen::Vector3d force = f[0] * normal;
    for (int k = 1; k < 3; ++k)
      force += f[k] * Eigen::Vector3d(con.frame[3 * k], con.frame[3 * k + 1], con.frame[3 * k + 2]);
    const double dt = model_->opt.timestep;
    impact_.impulseNs += sign * dt * force;
    impact_.normalImpulseNs += sign * dt * f[0] * normal;
    if (impact_.firstS < 0.0) {
      impact_.firstS = data_->time;
      const int foot = model_->geom_bodyid[con.geom1 == ballGeom_ ? con.geom2 : con.geom1];
      impact_.leftFoot = foot == leftFootBody_;
      impact_.footSpeedMps = pointSpeedMps(foot, con.pos);
    }
    impact_.lastS = data_->time;
  }
  if (impact_.firstS >= 0.0 && data_->time <= impact_.lastS + lola::kCycleS) {
    impact_.ballSpeedAfterMps =
        std::max(impact_.ballSpeedAfterMps, ballVelocityMps().head<2>().norm());
  }
}

double SimBody::pointSpeedMps(int body, const double* p) const {
  mjtNum v[6];  // angular, then linear, at the body's CoM, world frame
  mj_objectVelocity(model_, data_, mjOBJ_BODY, body, v, 0);
  const Eigen::Vector3d w{v[0], v[1], v[2]};
  const mjtNum* com = data_->xipos + 3 * body;
  const Eigen::Vector3d r{p[0] - com[0], p[1] - com[1], p[2] - com[2]};
  const Eigen::Vector3d vp = Eigen::Vector3d(v[3], v[4], v[5]) + w.cross(r);
  return vp.head<2>().norm();
}

void SimBody::setBallRolling(const Eigen::Vector2d& velocityMps) {
  // A free joint's qvel: linear velocity (world), then angular velocity in the ball's own
  // frame, which reset() aligned with the world. Rolling: ω = ẑ × v / r.
  mjtNum* v = data_->qvel + ballDof_;
  v[0] = velocityMps.x();
  v[1] = velocityMps.y();
  v[2] = 0.0;
  v[3] = -velocityMps.y() / physics_.ballRadiusM;
  v[4] = velocityMps.x() / physics_.ballRadiusM;
  v[5] = 0.0;
  mj_forward(model_, data_);
}

double SimBody::timeS() const { return data_->time; }

lola::JointArray<float> SimBody::jointPositions() const {
  lola::JointArray<float> q{};
  for (std::size_t i = 0; i < lola::kJointCount; ++i)
    q[i] = jointId_[i] >= 0 ? static_cast<float>(data_->qpos[qposAdr_[i]]) : target_[i];
  return q;
}

Eigen::Vector3f SimBody::accelerometer() const {
  // MuJoCo's accelerometer gives the specific force (+g upward when still); LoLA the reverse.
  const mjtNum* a = data_->sensordata + accelAdr_;
  return {-static_cast<float>(a[0]), -static_cast<float>(a[1]), -static_cast<float>(a[2])};
}

Eigen::Vector3f SimBody::gyroscope() const {
  if (physics_.gyroFrameMean) return gyroFrameMeanRadPerS_.cast<float>();
  const mjtNum* g = data_->sensordata + gyroAdr_;
  return {static_cast<float>(g[0]), static_cast<float>(g[1]), static_cast<float>(g[2])};
}

Eigen::Isometry3d SimBody::torsoInWorld() const { return bodyInWorld(torsoBody_); }

Eigen::Isometry3d SimBody::footInWorld(bool left) const {
  return bodyInWorld(left ? leftFootBody_ : rightFootBody_);
}

Eigen::Isometry3d SimBody::bodyInWorld(int body) const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  const mjtNum* x = data_->xpos + 3 * body;
  const mjtNum* r = data_->xmat + 9 * body;
  t.translation() = Eigen::Vector3d(x[0], x[1], x[2]);
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) t.linear()(row, col) = r[3 * row + col];
  return t;
}

Eigen::Vector2f SimBody::torsoAngles() const {
  // LoLA's torso angle x, y, read here (as the balance does) as roll and pitch of Rz·Ry·Rx.
  return model::rpyFromRotation(torsoInWorld().linear()).head<2>().cast<float>();
}

double SimBody::torsoTiltRad() const {
  const Eigen::Matrix3d r = torsoInWorld().linear();
  return std::acos(std::clamp(r(2, 2), -1.0, 1.0));
}

std::array<float, 8> SimBody::fsr(const model::FsrLayout& layout) const {
  std::array<float, 8> out{};
  for (int c = 0; c < data_->ncon; ++c) {
    const mjContact& con = data_->contact[c];
    int foot = -1;
    if (con.geom1 == leftSoleGeom_ || con.geom2 == leftSoleGeom_) foot = 0;
    if (con.geom1 == rightSoleGeom_ || con.geom2 == rightSoleGeom_) foot = 1;
    if (foot < 0) continue;
    mjtNum f[6];
    mj_contactForce(model_, data_, c, f);
    const double normalKg = std::abs(f[0]) / 9.81;
    // The contact point in the foot's frame, then shared among the four FSRs bilinearly.
    const int body = foot == 0 ? leftFootBody_ : rightFootBody_;
    const mjtNum* x = data_->xpos + 3 * body;
    const mjtNum* r = data_->xmat + 9 * body;
    const double dx = con.pos[0] - x[0], dy = con.pos[1] - x[1], dz = con.pos[2] - x[2];
    const double px = r[0] * dx + r[3] * dy + r[6] * dz;
    double py = r[1] * dx + r[4] * dy + r[7] * dz;
    if (foot == 1) py = -py;              // the right foot mirrored onto the left's layout
    const auto& xy = layout.leftFootXyM;  // the left foot's FL FR RL RR (nao_v6.yaml fsr)
    const double front = xy[0].x(), rear = xy[2].x();
    const double yLeft = xy[0].y(), yRight = xy[1].y();
    const double u = std::clamp((px - rear) / (front - rear), 0.0, 1.0);
    double v = std::clamp((py - yRight) / (yLeft - yRight), 0.0, 1.0);  // 1: the sensor at +y
    // On the right foot +y (mirrored) is its inner side, where its FR and RR sit.
    const std::size_t base = foot == 0 ? 0 : 4;
    const double fl = foot == 0 ? v : 1.0 - v;
    out[base + 0] += static_cast<float>(normalKg * u * fl);
    out[base + 1] += static_cast<float>(normalKg * u * (1.0 - fl));
    out[base + 2] += static_cast<float>(normalKg * (1.0 - u) * fl);
    out[base + 3] += static_cast<float>(normalKg * (1.0 - u) * (1.0 - fl));
  }
  return out;
}

SoleContact SimBody::soleContact(bool left) const {
  const int sole = left ? leftSoleGeom_ : rightSoleGeom_;
  SoleContact out;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (int c = 0; c < data_->ncon; ++c) {
    const mjContact& con = data_->contact[c];
    const bool onFloor = (con.geom1 == sole && con.geom2 == floorGeom_) ||
                         (con.geom2 == sole && con.geom1 == floorGeom_);
    if (!onFloor) continue;
    mjtNum f[6];
    mj_contactForce(model_, data_, c, f);
    const double n = std::abs(f[0]);  // the normal part, in the contact frame
    out.normalN += n;
    moment += n * Eigen::Vector3d(con.pos[0], con.pos[1], con.pos[2]);
  }
  const mjtNum* g = data_->geom_xpos + 3 * sole;
  out.copInWorldM =
      out.normalN > 0.0 ? Eigen::Vector3d(moment / out.normalN) : Eigen::Vector3d(g[0], g[1], g[2]);
  return out;
}

Eigen::Vector3d SimBody::ballPositionM() const {
  const mjtNum* b = data_->qpos + ballQpos_;
  return {b[0], b[1], b[2]};
}

Eigen::Vector3d SimBody::ballVelocityMps() const {
  const mjtNum* v = data_->qvel + ballDof_;
  return {v[0], v[1], v[2]};
}

double SimBody::totalMassKg() const { return model_->body_subtreemass[torsoBody_]; }

Eigen::Vector3d SimBody::comInWorldM() const {
  const mjtNum* c = data_->subtree_com + 3 * torsoBody_;
  return {c[0], c[1], c[2]};
}

bool SimBody::saveXml(const std::string& path) const {
  std::array<char, 1000> error{};
  return mj_saveLastXML(path.c_str(), model_, error.data(), static_cast<int>(error.size())) == 1;
}

}  // namespace naokick::physics

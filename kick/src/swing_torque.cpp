#include "naokick/kick/swing_torque.hpp"

#include <cmath>
#include <limits>

#include "second_difference.hpp"

namespace naokick::kick {

namespace {

using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::Vector3d;
using model::kLegJointCount;

constexpr double kGravityMps2 = 9.81;

/// Joint i's axis in {R}: HipYawPitch's own axis, the rolls x, the pitches y of its frame.
Vector3d axisInRobot(const model::RobotModel& m, model::Side side, const LegState& s,
                     std::size_t i) {
  const Matrix3d r = s.linkInRobot[i].linear();
  if (i == 0) return r * m.hipYawPitchAxisOf(side);
  const bool roll =
      i == model::index(model::LegJoint::HipRoll) || i == model::index(model::LegJoint::AnkleRoll);
  return roll ? r.col(0) : r.col(1);
}

/// The angular velocity (rad/s, {R}) that turns a into b in h seconds.
Vector3d angularVelocity(const Matrix3d& a, const Matrix3d& b, double h) {
  const Eigen::AngleAxisd turn(b * a.transpose());
  return turn.axis() * turn.angle() / h;
}

/// What link l needs from the joints above it, at the middle state: the force and its moment
/// about the origin of {R} (N, N·m).
struct Wrench {
  Vector3d forceN = Vector3d::Zero();
  Vector3d momentNm = Vector3d::Zero();
};

Wrench linkWrench(const model::LinkMass& link, const Isometry3d& f0, double h1,
                  const Isometry3d& f1, double h2, const Isometry3d& f2) {
  const Vector3d c0 = f0 * link.comM;
  const Vector3d c1 = f1 * link.comM;
  const Vector3d c2 = f2 * link.comM;
  const Vector3d accel = secondDifference(c0, c1, c2, h1, h2);
  Wrench w;
  w.forceN = link.massKg * (accel + Vector3d(0.0, 0.0, kGravityMps2));
  w.momentNm = c1.cross(w.forceN);
  if (link.inertiaKgM2) {
    // Of the orientation, through the two steps' angular velocities.
    const Vector3d alpha = 2.0 *
                           (angularVelocity(f1.linear(), f2.linear(), h2) -
                            angularVelocity(f0.linear(), f1.linear(), h1)) /
                           (h1 + h2);
    const Matrix3d inertia = f1.linear() * *link.inertiaKgM2 * f1.linear().transpose();
    w.momentNm += inertia * alpha;
  }
  return w;
}

}  // namespace

LegState legStateOf(const model::RobotModel& m, model::Side side, const Isometry3d& torsoInRobot,
                    const model::JointAngles& q) {
  LegState s;
  s.q = model::legAngles(q, side);
  const auto frames = model::legLinkFramesInTorso(m, side, s.q);
  for (std::size_t i = 0; i < kLegJointCount; ++i) s.linkInRobot[i] = torsoInRobot * frames[i];
  return s;
}

double motorLoad(double torqueNm, double speedRadPerS, double stallTorqueNm,
                 double noLoadSpeedRadPerS) {
  const double limitNm =
      model::motorTorqueLimitNm(stallTorqueNm, noLoadSpeedRadPerS, torqueNm, speedRadPerS);
  if (limitNm <= 0.0) return std::numeric_limits<double>::infinity();
  return std::abs(torqueNm) / limitNm;
}

LegTorques legTorquesAt(const model::RobotModel& m, const model::JointLimits& limits,
                        model::Side side, const LegState& s0, double t0, const LegState& s1,
                        double t1, const LegState& s2, double t2) {
  const double h1 = t1 - t0;
  const double h2 = t2 - t1;
  const std::size_t s = side == model::Side::Left ? 0 : 1;
  // From the foot up: each joint carries every link below it (its own link included).
  Wrench below;
  LegTorques out;
  for (std::size_t i = kLegJointCount; i-- > 0;) {
    const Wrench w =
        linkWrench(m.leg[s][i], s0.linkInRobot[i], h1, s1.linkInRobot[i], h2, s2.linkInRobot[i]);
    below.forceN += w.forceN;
    below.momentNm += w.momentNm;
    const Vector3d p = s1.linkInRobot[i].translation();
    const Vector3d aboutJoint = below.momentNm - p.cross(below.forceN);
    const double speed = (s2.q[i] - s0.q[i]) / (h1 + h2);
    const double accel = secondDifference(s0.q[i], s1.q[i], s2.q[i], h1, h2);
    const lola::Joint joint = model::lolaJoint(side, static_cast<model::LegJoint>(i));
    const model::MotorClass& motor = m.motors.of(joint);
    out.torqueNm[i] =
        axisInRobot(m, side, s1, i).dot(aboutJoint) + motor.reflectedInertiaKgM2 * accel;
    out.speedRadPerS[i] = speed;
    if (i == 0) continue;  // HipYawPitch: shared with the support leg (header)
    out.load[i] = motorLoad(out.torqueNm[i], speed, motor.stallTorqueNm,
                            limits[lola::index(joint)].speedRadPerS);
  }
  return out;
}

}  // namespace naokick::kick

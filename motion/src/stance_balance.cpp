#include "naokick/motion/stance_balance.hpp"

#include <algorithm>
#include <cmath>

#include "naokick/model/centre_of_pressure.hpp"
#include "naokick/model/forward_kinematics.hpp"
#include "naokick/model/rotation.hpp"

namespace naokick::motion {

namespace kin = model;
using lola::Joint;

StanceBalance::StanceBalance(const BalanceConfig& config, const kin::RobotModel& model)
    : config_(config), model_(model) {}

void StanceBalance::observe(const lola::SensorFrame& sensors) {
  for (const float g : sensors.gyroscope) {
    if (g != 0.0F) imuLive_ = true;  // a real gyro is never exactly zero for long
  }
}

double StanceBalance::apply(JointAngles& q, Support support, const lola::SensorFrame& sensors,
                            const std::optional<Eigen::Vector2d>& zmpInSoleM) {
  if (!config_.enabled || !imuLive_) return 0.0;
  release(q, support);
  if (support == Support::Both) return 0.0;
  const kin::Side side = support == Support::Left ? kin::Side::Left : kin::Side::Right;
  // The torso's orientation if the support sole lies flat: the inverse of the sole's in the
  // torso frame. Its roll and pitch are what the IMU should read.
  const Eigen::Matrix3d torsoInSole =
      kin::soleInTorso(model_, side, kin::legAngles(q, side)).linear().transpose();
  const Eigen::Vector3d planned = kin::rpyFromRotation(torsoInSole);
  const double rollError = static_cast<double>(sensors.angles[0]) - planned.x();
  const double pitchError = static_cast<double>(sensors.angles[1]) - planned.y();
  const double limit = config_.maxCorrectionRad;
  // A roll (pitch) of the leg's ankle or hip in the positive sense turns the body above it
  // the negative way, so the IMU's correction has the error's sign. The CoP's goes the other
  // way: a CoP ahead of the plan's is the toes pressing too hard, and the ankle gives way
  // (toes up) so that the sole stays flat instead of levering the heel up.
  const Eigen::Vector2d cop = copError(side, sensors, zmpInSoleM);
  const double roll =
      std::clamp(config_.rollGain * rollError + config_.rollRateGainS * sensors.gyroscope[0] +
                     config_.copRollGainRadPerM * cop.y(),
                 -limit, limit);
  const double pitch =
      std::clamp(config_.pitchGain * pitchError + config_.pitchRateGainS * sensors.gyroscope[1] -
                     config_.copPitchGainRadPerM * cop.x(),
                 -limit, limit);
  distribute(q, side, roll, pitch);
  held_[kin::sideIndex(side)] = {roll, pitch};
  const double size = std::max(std::abs(roll), std::abs(pitch));
  maxApplied_ = std::max(maxApplied_, size);
  return size;
}

void StanceBalance::release(JointAngles& q, Support support) {
  // Let go gradually while both feet are down; a leg in the air (the other alone supports) is
  // let go of at once, so that its sole lands as planned.
  const double keep = support == Support::Both ? 1.0 - config_.releasePerFrame : 0.0;
  for (kin::Side side : {kin::Side::Left, kin::Side::Right}) {
    if (kin::supportOn(side) == support) continue;  // set anew below
    Correction& c = held_[kin::sideIndex(side)];
    c = {keep * c.roll, keep * c.pitch};
    distribute(q, side, c.roll, c.pitch);
  }
}

void StanceBalance::distribute(JointAngles& q, kin::Side side, double roll, double pitch) const {
  const bool left = side == kin::Side::Left;
  // At the hip, a roll correction moves the upper body back over the sole and its reaction
  // presses the sole's far edge down; at the ankle it presses the near edge, the one the foot
  // is tipping over. So roll goes mostly to the hip (config), pitch to the ankle.
  const double rollHip = config_.rollHipShare;
  const double pitchHip = config_.pitchHipShare;
  q[left ? Joint::LAnkleRoll : Joint::RAnkleRoll] += (1.0 - rollHip) * roll;
  q[left ? Joint::LHipRoll : Joint::RHipRoll] += rollHip * roll;
  q[left ? Joint::LAnklePitch : Joint::RAnklePitch] += (1.0 - pitchHip) * pitch;
  q[left ? Joint::LHipPitch : Joint::RHipPitch] += pitchHip * pitch;
}

Eigen::Vector2d StanceBalance::copError(kin::Side side, const lola::SensorFrame& sensors,
                                        const std::optional<Eigen::Vector2d>& zmpInSoleM) {
  if (!zmpInSoleM) return Eigen::Vector2d::Zero();  // the plan says nothing of its ZMP
  const std::optional<Eigen::Vector2d> cop = kin::centreOfPressure(
      model_.fsr, side, kin::footFsrKg(sensors.fsr, side), config_.copMinLoadKg);
  if (!cop) return Eigen::Vector2d::Zero();  // the FSRs carry nothing: dead, or the foot is up
  // While the swing foot still bears weight the support foot's CoP is not the body's.
  const kin::Side swing = kin::otherSide(side);
  if (kin::centreOfPressure(model_.fsr, swing, kin::footFsrKg(sensors.fsr, swing),
                            config_.copMinLoadKg)) {
    return Eigen::Vector2d::Zero();
  }
  // The sensors place a CoP only inside their rectangle: compare with the plan's ZMP moved in.
  const Eigen::Vector2d error = *cop - kin::clampToFsrRectangle(model_.fsr, side, *zmpInSoleM);
  const double band = config_.copDeadBandM;
  const auto outside = [band](double e) {
    return e > band ? e - band : (e < -band ? e + band : 0.0);
  };
  const Eigen::Vector2d past(outside(error.x()), outside(error.y()));
  maxCopError_ = std::max(maxCopError_, past.cwiseAbs().maxCoeff());
  return past;
}

}  // namespace naokick::motion

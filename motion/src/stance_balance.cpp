#include "naokick/motion/stance_balance.hpp"

#include <algorithm>
#include <cmath>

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

double StanceBalance::apply(JointAngles& q, Support support, const lola::SensorFrame& sensors) {
  if (!config_.enabled || !imuLive_ || support == Support::Both) return 0.0;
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
  // the negative way, so the correction has the error's sign.
  const double roll = std::clamp(
      config_.rollGain * rollError + config_.rollRateGainS * sensors.gyroscope[0], -limit, limit);
  const double pitch =
      std::clamp(config_.pitchGain * pitchError + config_.pitchRateGainS * sensors.gyroscope[1],
                 -limit, limit);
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
  const double size = std::max(std::abs(roll), std::abs(pitch));
  maxApplied_ = std::max(maxApplied_, size);
  return size;
}

}  // namespace naokick::motion

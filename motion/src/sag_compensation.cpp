#include "naokick/motion/sag_compensation.hpp"

#include <algorithm>
#include <cmath>

namespace naokick::motion {
namespace {

using lola::Joint;

/// The support leg's joints the correction may act on, in kSagJointNames' order. Not
/// HipYawPitch: both legs share its motor, and the kicking leg's IK has already spent the rest of
/// it.
constexpr std::array<Joint, 5> kLeft{Joint::LHipRoll, Joint::LHipPitch, Joint::LKneePitch,
                                     Joint::LAnklePitch, Joint::LAnkleRoll};
constexpr std::array<Joint, 5> kRight{Joint::RHipRoll, Joint::RHipPitch, Joint::RKneePitch,
                                      Joint::RAnklePitch, Joint::RAnkleRoll};

constexpr bool namedAsTheConfig(const std::array<Joint, 5>& joints, char side) {
  for (std::size_t k = 0; k < joints.size(); ++k) {
    const std::string_view n = lola::name(joints[k]);
    if (n.front() != side || n.substr(1) != kSagJointNames[k]) return false;
  }
  return true;
}
static_assert(namedAsTheConfig(kLeft, 'L') && namedAsTheConfig(kRight, 'R'),
              "kLeft and kRight must follow kSagJointNames, which the config's list is read by");

}  // namespace

SagCompensation::SagCompensation(const SagConfig& config) : config_(config) {
  for (std::size_t k = 0; k < config.joints.size(); ++k) {
    learnsOnLeft_[kLeft[k]] = config.joints[k];
    learnsOnRight_[kRight[k]] = config.joints[k];
  }
}

const lola::JointArray<bool>* SagCompensation::learning(Support support) const {
  if (!live_) return nullptr;
  if (support == Support::Left) return &learnsOnLeft_;
  if (support == Support::Right) return &learnsOnRight_;
  return nullptr;
}

void SagCompensation::observe(const lola::SensorFrame& sensors, Support support, bool imuLive) {
  live_ = config_.enabled && imuLive;
  const lola::JointArray<bool>* learns = learning(support);
  const auto latency = static_cast<std::size_t>(config_.latencyFrames);
  if (learns == nullptr || ticks_ < latency) return;
  // What the joints were told `latency` frames ago is what they answer to now.
  const JointAngles& told = commanded_[(ticks_ - latency) % kHistory];
  const double limit = config_.maxCorrectionRad;
  for (std::size_t i = 0; i < told.size(); ++i) {
    if (!(*learns)[i]) continue;
    const double error = told[i] - static_cast<double>(sensors.position[i]);
    correction_[i] = std::clamp(correction_[i] + config_.gainPerFrame * error, -limit, limit);
  }
}

double SagCompensation::apply(JointAngles& q, Support support) {
  commanded_[ticks_ % kHistory] = q;
  ++ticks_;
  // Every joint not learning now lets its correction go, a share a frame (no jump).
  const lola::JointArray<bool>* learns = learning(support);
  const double keep = 1.0 - config_.releasePerFrame;
  double largest = 0.0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (learns == nullptr || !(*learns)[i]) correction_[i] *= keep;
    q[i] += correction_[i];
    largest = std::max(largest, std::abs(correction_[i]));
  }
  maxApplied_ = std::max(maxApplied_, largest);
  return largest;
}

}  // namespace naokick::motion

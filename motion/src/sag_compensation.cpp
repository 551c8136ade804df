#include "naokick/motion/sag_compensation.hpp"

#include <algorithm>
#include <cmath>

namespace naokick::motion {
namespace {

using lola::Joint;

/// The support leg's joints the correction acts on. Not HipYawPitch: both legs share its motor,
/// and the kicking leg's IK has already spent the rest of it.
constexpr std::array<Joint, 5> kLeft{Joint::LHipRoll, Joint::LHipPitch, Joint::LKneePitch,
                                     Joint::LAnklePitch, Joint::LAnkleRoll};
constexpr std::array<Joint, 5> kRight{Joint::RHipRoll, Joint::RHipPitch, Joint::RKneePitch,
                                      Joint::RAnklePitch, Joint::RAnkleRoll};

const std::array<Joint, 5>* learntJoints(Support support) {
  if (support == Support::Left) return &kLeft;
  if (support == Support::Right) return &kRight;
  return nullptr;
}

}  // namespace

SagCompensation::SagCompensation(const SagConfig& config) : config_(config) {}

void SagCompensation::observe(const lola::SensorFrame& sensors, Support support, bool imuLive) {
  live_ = config_.enabled && imuLive;
  const auto* joints = learntJoints(support);
  const auto latency = static_cast<std::size_t>(config_.latencyFrames);
  if (!live_ || joints == nullptr || ticks_ < latency) return;
  // What the joints were told `latency` frames ago is what they answer to now.
  const JointAngles& told = commanded_[(ticks_ - latency) % kHistory];
  const double limit = config_.maxCorrectionRad;
  for (std::size_t k = 0; k < joints->size(); ++k) {
    if (!config_.joints[k]) continue;
    const Joint j = (*joints)[k];
    const double error = told[j] - static_cast<double>(sensors.position[j]);
    correction_[j] = std::clamp(correction_[j] + config_.gainPerFrame * error, -limit, limit);
  }
}

double SagCompensation::apply(JointAngles& q, Support support) {
  commanded_[ticks_ % kHistory] = q;
  ++ticks_;
  // Every joint not learning now lets its correction go, a share a frame (no jump).
  const auto* learning = live_ ? learntJoints(support) : nullptr;
  const double keep = 1.0 - config_.releasePerFrame;
  double largest = 0.0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    const bool learnt = learning != nullptr && std::find(learning->begin(), learning->end(),
                                                         static_cast<Joint>(i)) != learning->end();
    if (!learnt) correction_[i] *= keep;
    q[i] += correction_[i];
    largest = std::max(largest, std::abs(correction_[i]));
  }
  maxApplied_ = std::max(maxApplied_, largest);
  return largest;
}

}  // namespace naokick::motion

#include "naokick/motion/joint_motion.hpp"

#include <algorithm>
#include <cmath>

namespace naokick::motion {

void JointMotion::start(const JointAngles& from, const JointAngles& to, double minDurationS,
                        const JointStiffness& stiffnessFrom, const JointStiffness& stiffnessTo,
                        double stiffnessRampS, const model::JointLimits& limits,
                        double speedFraction) {
  to_ = to;
  path_.start(from, std::span<const JointAngles>(&to_, 1), minDurationS, stiffnessFrom, stiffnessTo,
              stiffnessRampS, limits, speedFraction);
}

void JointMotion::step(JointAngles& position, JointStiffness& stiffness) {
  path_.step(position, stiffness);
}

}  // namespace naokick::motion

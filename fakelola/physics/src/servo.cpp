#include "naokick/physics/servo.hpp"

#include <algorithm>
#include <cmath>

namespace naokick::physics {

double servoTorque(const ServoParams& p, double stiffness, double targetRad, double qRad,
                   double qDotRadPerS) {
  const double s = std::clamp(stiffness, 0.0, 1.0);
  if (s <= 0.0) return 0.0;
  const double wanted = s * (p.kpNmPerRad * (targetRad - qRad) - p.kdNmsPerRad * qDotRadPerS);
  // Driving along the motion, back-EMF leaves less torque the faster the joint turns; against
  // the motion (braking) the whole stall torque is there.
  const bool driving = wanted * qDotRadPerS > 0.0;
  const double speedShare =
      driving ? std::max(0.0, 1.0 - std::abs(qDotRadPerS) / p.noLoadSpeedRadPerS) : 1.0;
  const double limit = s * p.stallTorqueNm * speedShare;
  return std::clamp(wanted, -limit, limit);
}

}  // namespace naokick::physics

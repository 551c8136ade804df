#include "naokick/physics/servo.hpp"

#include <algorithm>

#include "naokick/model/motors.hpp"

namespace naokick::physics {

double servoTorque(const ServoParams& p, double stiffness, double targetRad, double qRad,
                   double qDotRadPerS) {
  const double s = std::clamp(stiffness, 0.0, 1.0);
  if (s <= 0.0) return 0.0;
  const double wanted = s * (p.kpNmPerRad * (targetRad - qRad) - p.kdNmsPerRad * qDotRadPerS);
  const double limit =
      s * model::motorTorqueLimitNm(p.stallTorqueNm, p.noLoadSpeedRadPerS, wanted, qDotRadPerS);
  return std::clamp(wanted, -limit, limit);
}

}  // namespace naokick::physics

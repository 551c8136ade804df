#pragma once
// One joint's servo as the NAO's motor boards run it: a position loop whose gain and torque
// limit scale with the commanded Stiffness, on a DC motor whose torque falls linearly from
// stall at rest to zero at its no-load speed. So no joint outruns its motor, and a joint with
// stiffness 0 is limp. Real-time safe.

namespace naokick::physics {

struct ServoParams {
  double kpNmPerRad = 0.0;   // at stiffness 1
  double kdNmsPerRad = 0.0;  // at stiffness 1
  double stallTorqueNm = 0.0;
  double noLoadSpeedRadPerS = 0.0;
};

/// The joint torque (N·m) for this step.
double servoTorque(const ServoParams& p, double stiffness, double targetRad, double qRad,
                   double qDotRadPerS);

}  // namespace naokick::physics

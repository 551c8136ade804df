// The servo law: stiffness scales it, the stall torque bounds it, the no-load speed ends it.

#include <gtest/gtest.h>

#include "naokick/physics/servo.hpp"

namespace naokick::physics {
namespace {

const ServoParams kKnee{155.8, 1.87, 7.79, 6.40};

TEST(PhysicsServo, LimpAtStiffnessZero) { EXPECT_EQ(servoTorque(kKnee, 0.0, 1.0, 0.0, 0.0), 0.0); }

TEST(PhysicsServo, ProportionalForSmallErrors) {
  EXPECT_NEAR(servoTorque(kKnee, 1.0, 0.01, 0.0, 0.0), 1.558, 1e-9);
  EXPECT_NEAR(servoTorque(kKnee, 0.5, 0.01, 0.0, 0.0), 0.779, 1e-9);
}

TEST(PhysicsServo, StallTorqueScaledByStiffnessBoundsIt) {
  EXPECT_NEAR(servoTorque(kKnee, 1.0, 1.0, 0.0, 0.0), 7.79, 1e-9);
  EXPECT_NEAR(servoTorque(kKnee, 0.4, -1.0, 0.0, 0.0), -0.4 * 7.79, 1e-9);
}

TEST(PhysicsServo, NoDrivingTorqueAtTheNoLoadSpeed) {
  // Far from the target and already at the no-load speed: nothing more to give.
  EXPECT_NEAR(servoTorque(kKnee, 1.0, 3.0, 0.0, 6.40), 0.0, 1e-9);
  // Half speed: half the stall torque is left.
  EXPECT_NEAR(servoTorque(kKnee, 1.0, 3.0, 0.0, 3.20), 0.5 * 7.79, 1e-9);
  // Braking (the target behind the motion) has the whole stall torque.
  EXPECT_NEAR(servoTorque(kKnee, 1.0, -3.0, 0.0, 6.40), -7.79, 1e-9);
}

}  // namespace
}  // namespace naokick::physics

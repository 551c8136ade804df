// The support leg's sag compensation: a joint that holds its command short by a steady error
// comes to the command through the loop (its own effect seen 3 frames late), only the
// configured joints of the support leg learn, the correction is bounded, let go without a jump
// in double support, and inert without a live IMU.

#include <gtest/gtest.h>

#include <cmath>
#include <deque>

#include "naokick/motion/sag_compensation.hpp"

namespace naokick::motion {
namespace {

using lola::Joint;

SagConfig hipRollOnly(double gain = 0.15) {
  SagConfig c;
  c.enabled = true;
  c.gainPerFrame = gain;
  c.latencyFrames = 3;
  c.maxCorrectionRad = 0.05;
  c.releasePerFrame = 0.1;
  c.joints = {true, false, false, false, false};
  return c;
}

/// A body whose joints take a command 3 frames late and sag by `sag` on each joint.
struct SaggingBody {
  lola::JointArray<double> sag{};
  std::deque<JointAngles> inFlight;
  lola::SensorFrame frame;

  void command(const JointAngles& q) {
    inFlight.push_back(q);
    if (inFlight.size() > 3) inFlight.pop_front();
    // The joints answer to the command sent 3 frames ago (the front once the pipe is full).
    for (std::size_t i = 0; i < q.size(); ++i) {
      frame.position[i] = static_cast<float>(inFlight.front()[i] - sag[i]);
    }
  }
};

/// Runs `frames` ticks of a constant planned pose in `support`; returns the last command.
JointAngles run(SagCompensation& s, SaggingBody& body, Support support, int frames,
                bool imuLive = true) {
  JointAngles q{};
  for (int k = 0; k < frames; ++k) {
    s.observe(body.frame, support, imuLive);
    q = JointAngles{};
    s.apply(q, support);
    body.command(q);
  }
  return q;
}

TEST(SagCompensation, ASaggingSupportHipComesToItsCommandThroughTheLoop) {
  SagCompensation s(hipRollOnly());
  SaggingBody body;
  body.sag[Joint::LHipRoll] = 0.01;
  body.sag[Joint::LKneePitch] = 0.02;  // not configured: left alone
  run(s, body, Support::Left, 120);
  EXPECT_NEAR(body.frame.position[Joint::LHipRoll], 0.0, 1e-5);
  EXPECT_NEAR(s.correction()[Joint::LHipRoll], 0.01, 1e-5);
  EXPECT_EQ(s.correction()[Joint::LKneePitch], 0.0);
  EXPECT_EQ(s.correction()[Joint::RHipRoll], 0.0);  // the kicking leg's hip is not learnt
}

TEST(SagCompensation, TheLoopDoesNotOvershootMuchAndSettlesWithinASecond) {
  SagCompensation s(hipRollOnly());
  SaggingBody body;
  body.sag[Joint::LHipRoll] = 0.01;
  double largest = 0.0;
  int settled = -1;
  for (int k = 0; k < 200; ++k) {
    run(s, body, Support::Left, 1);
    const double c = s.correction()[Joint::LHipRoll];
    largest = std::max(largest, c);
    if (settled < 0 && std::abs(c - 0.01) < 0.0005 && k > 3) settled = k;
  }
  EXPECT_LT(largest, 0.0125);  // at 0.15 a frame and 3 frames late: ~10 % overshoot
  EXPECT_GE(settled, 0);
  EXPECT_LT(settled, 83);  // one second of frames
}

TEST(SagCompensation, TheCorrectionIsBounded) {
  SagCompensation s(hipRollOnly());
  SaggingBody body;
  body.sag[Joint::RHipRoll] = 0.2;  // far more than any servo sags: a joint that is blocked
  run(s, body, Support::Right, 300);
  EXPECT_DOUBLE_EQ(s.correction()[Joint::RHipRoll], 0.05);
  EXPECT_DOUBLE_EQ(s.maxCorrectionRad(), 0.05);
}

TEST(SagCompensation, DoubleSupportLetsTheCorrectionGoAFractionAFrame) {
  SagCompensation s(hipRollOnly());
  SaggingBody body;
  body.sag[Joint::LHipRoll] = 0.01;
  run(s, body, Support::Left, 120);
  double before = s.correction()[Joint::LHipRoll];
  for (int k = 0; k < 60; ++k) {
    run(s, body, Support::Both, 1);
    const double now = s.correction()[Joint::LHipRoll];
    EXPECT_NEAR(now, 0.9 * before, 1e-12);  // release_per_frame 0.1: no jump
    before = now;
  }
  EXPECT_LT(before, 1e-4);
}

TEST(SagCompensation, InertWithoutALiveImuOrWhenDisabled) {
  SaggingBody body;
  body.sag[Joint::LHipRoll] = 0.01;
  SagCompensation dead(hipRollOnly());
  run(dead, body, Support::Left, 60, /*imuLive=*/false);
  EXPECT_EQ(dead.correction()[Joint::LHipRoll], 0.0);
  SagConfig off = hipRollOnly();
  off.enabled = false;
  SagCompensation disabled(off);
  SaggingBody body2;
  body2.sag[Joint::LHipRoll] = 0.01;
  const JointAngles q = run(disabled, body2, Support::Left, 60);
  EXPECT_EQ(q, JointAngles{});
}

}  // namespace
}  // namespace naokick::motion

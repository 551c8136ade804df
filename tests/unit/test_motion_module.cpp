#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "following_body.hpp"
#include "motion_fixture.hpp"
#include "naokick/motion/motion_module.hpp"

namespace naokick::motion {
namespace {

using lola::Joint;
using test::realConfig;
using test::realRobot;
using test::runUntil;
using Body = test::FollowingBody;

TEST(MotionModule, StaysLimpUntilAskedThenStandsAndSitsOnChestPresses) {
  MotionModule m(realRobot(), realConfig());
  Body body;
  for (int n = 0; n < 100; ++n) {
    const auto& cmd = m.tick(body.frame, {});
    for (float s : cmd.stiffness) ASSERT_EQ(s, 0.0F);
    body.follow(cmd);
  }
  EXPECT_EQ(m.state(), State::Limp);

  body.press(true);
  body.follow(m.tick(body.frame, {}));
  EXPECT_EQ(m.state(), State::StandingUp);
  body.press(true);  // holding the button is one press, not many
  body.follow(m.tick(body.frame, {}));
  body.press(false);
  ASSERT_GT(runUntil(m, body, State::Standing, 2000), 0);
  for (std::size_t i = 0; i < lola::kJointCount; ++i) {
    EXPECT_NEAR(body.frame.position[i], realConfig().stand.postureRad[i], 1e-4)
        << lola::kJointNames[i];
  }

  body.press(true);
  body.follow(m.tick(body.frame, {}));
  body.press(false);
  EXPECT_EQ(m.state(), State::SittingDown);
  ASSERT_GT(runUntil(m, body, State::Done, 2000), 0);
  for (float s : m.lastCommand().stiffness) EXPECT_EQ(s, 0.0F);
  for (std::size_t i = 0; i < lola::kJointCount; ++i) {
    EXPECT_NEAR(body.frame.position[i], realConfig().sit.postureRad[i], 1e-4)
        << lola::kJointNames[i];
  }
}

TEST(MotionModule, StopWhileStandingSitsDownFirstAndStopWhileLimpEndsAtOnce) {
  {
    MotionModule m(realRobot(), realConfig());
    Body body;
    ASSERT_GT(runUntil(m, body, State::Standing, 2000, {.stand = true, .stop = false}), 0);
    body.follow(m.tick(body.frame, {.stand = true, .stop = true}));
    EXPECT_EQ(m.state(), State::SittingDown);
    EXPECT_GT(runUntil(m, body, State::Done, 2000, {.stand = true, .stop = true}), 100)
        << "sitting down takes seconds, not a tick";
  }
  {
    MotionModule m(realRobot(), realConfig());
    Body body;
    m.tick(body.frame, {.stand = false, .stop = true});
    EXPECT_TRUE(m.finished());
  }
}

TEST(MotionModule, StandUpKeepsStiffnessUnderItsRampAndJointsUnderTheirSpeed) {
  const auto& cfg = realConfig();
  MotionModule m(realRobot(), cfg);
  Body body;
  lola::ActuatorFrame prev = m.tick(body.frame, {});
  body.follow(prev);
  double t = 0.0;
  for (int n = 0; n < 600; ++n) {
    const lola::ActuatorFrame cmd = m.tick(body.frame, {.stand = true, .stop = false});
    t += kCycleS;
    for (std::size_t i = 0; i < lola::kJointCount; ++i) {
      ASSERT_LE(cmd.stiffness[i],
                cfg.stand.stiffness[i] * std::min(1.0, t / cfg.stand.stiffnessRampS) + 1e-5)
          << lola::kJointNames[i] << " at t = " << t;
      ASSERT_LE(std::abs(cmd.position[i] - prev.position[i]),
                realRobot().limits[i].maxStepRad(cfg.safety.speedFraction) + 1e-5);
    }
    prev = cmd;
    body.follow(cmd);
  }
  EXPECT_EQ(m.state(), State::Standing);
  EXPECT_EQ(m.safety().counters().rateLimited, 0U) << "the plan itself respects the speeds";
}

TEST(MotionModule, ReconnectRestartsFromTheMeasuredPoseWithoutAJump) {
  const auto& cfg = realConfig();
  MotionModule m(realRobot(), cfg);
  Body body;
  ASSERT_GT(runUntil(m, body, State::Standing, 2000, {.stand = true, .stop = false}), 0);
  // LoLA restarts: the robot collapsed to the sitting pose and is limp.
  m.onReconnect();
  Body fresh;
  const lola::ActuatorFrame& cmd = m.tick(fresh.frame, {.stand = true, .stop = false});
  EXPECT_EQ(m.state(), State::StandingUp);
  for (std::size_t i = 0; i < lola::kJointCount; ++i) {
    EXPECT_LE(std::abs(cmd.position[i] - fresh.frame.position[i]),
              realRobot().limits[i].maxStepRad(cfg.safety.speedFraction) + 1e-5)
        << lola::kJointNames[i];
    EXPECT_LE(cmd.stiffness[i], cfg.safety.stiffnessRatePerS * kCycleS + 1e-6);
  }
}

TEST(MotionModule, FaultyFramesHoldThenSitDown) {
  const auto& cfg = realConfig();
  MotionModule m(realRobot(), cfg);
  Body body;
  ASSERT_GT(runUntil(m, body, State::Standing, 2000, {.stand = true, .stop = false}), 0);
  const lola::ActuatorFrame before = m.lastCommand();
  const lola::ActuatorFrame& held = m.tickWithoutSensors({});
  EXPECT_EQ(held.position, before.position);
  for (int n = 1; n < cfg.safety.lostFramesLimp; ++n) m.tickWithoutSensors({});
  EXPECT_EQ(m.state(), State::SittingDown);
}

/// A fault while a kick plays: the last safe command is held for kFaultHoldS, then the robot
/// sits down and lets go, every command inside the limits and the joint speeds.
TEST(MotionModule, AFaultHoldsTheLastSafeCommandThenSitsDownAndReleases) {
  const auto& cfg = realConfig();
  MotionModule m(realRobot(), cfg);
  Body body;
  ASSERT_GT(runUntil(m, body, State::Standing, 2000, {.stand = true, .stop = false}), 0);
  const lola::ActuatorFrame before = m.lastCommand();
  m.onFault(Fault::TickThrew);
  EXPECT_EQ(m.state(), State::Holding);
  EXPECT_EQ(m.fault(), Fault::TickThrew);
  const auto holdTicks = static_cast<int>(std::ceil(MotionModule::kFaultHoldS / kCycleS));
  lola::ActuatorFrame prev = before;
  int n = 0;
  for (; n < 3000 && !m.finished(); ++n) {
    // Whatever is asked meanwhile (stand, a play) is not taken up.
    const lola::ActuatorFrame cmd = m.tick(body.frame, {.stand = true, .stop = false});
    if (n < holdTicks - 1) {
      EXPECT_EQ(m.state(), State::Holding) << n;
      EXPECT_EQ(cmd.position, before.position) << n;
    }
    for (std::size_t i = 0; i < lola::kJointCount; ++i) {
      ASSERT_TRUE(realRobot().limits[i].contains(cmd.position[i])) << lola::kJointNames[i];
      ASSERT_LE(std::abs(cmd.position[i] - prev.position[i]),
                realRobot().limits[i].maxStepRad(cfg.safety.speedFraction) + 1e-5)
          << lola::kJointNames[i] << " at tick " << n;
    }
    prev = cmd;
    body.follow(cmd);
  }
  EXPECT_TRUE(m.finished()) << stateName(m.state());
  EXPECT_GT(n, holdTicks + 100) << "held, then a sit-down of seconds";
  for (float s : m.lastCommand().stiffness) EXPECT_EQ(s, 0.0F);
  for (std::size_t i = 0; i < lola::kJointCount; ++i) {
    EXPECT_NEAR(body.frame.position[i], cfg.sit.postureRad[i], 1e-4) << lola::kJointNames[i];
  }
}

TEST(MotionModule, AFaultWhileLimpFinishesAndTheFirstFaultIsKept) {
  MotionModule m(realRobot(), realConfig());
  Body body;
  body.follow(m.tick(body.frame, {}));
  m.onFault(Fault::EncodeFailed);
  m.onFault(Fault::TickThrew);
  EXPECT_TRUE(m.finished());
  EXPECT_EQ(m.fault(), Fault::EncodeFailed);
  EXPECT_EQ(faultName(m.fault()), "encode-failed");
}

/// The last resort: the last safe pose, the stiffness let down at its rate until it is 0.
TEST(MotionModule, TheLastResortLetsTheStiffnessDownAtItsRate) {
  const auto& cfg = realConfig();
  MotionModule m(realRobot(), cfg);
  Body body;
  ASSERT_GT(runUntil(m, body, State::Standing, 2000, {.stand = true, .stop = false}), 0);
  const lola::ActuatorFrame before = m.lastCommand();
  lola::ActuatorFrame prev = before;
  int n = 0;
  for (; n < 1000 && !m.finished(); ++n) {
    const lola::ActuatorFrame& cmd = m.releaseLastSafeCommand();
    EXPECT_EQ(cmd.position, before.position);
    for (std::size_t i = 0; i < lola::kJointCount; ++i) {
      ASSERT_LE(prev.stiffness[i] - cmd.stiffness[i],
                cfg.safety.stiffnessRatePerS * kCycleS + 1e-6);
    }
    prev = cmd;
  }
  EXPECT_TRUE(m.finished());
  EXPECT_GT(n, 10);
  for (float s : m.lastCommand().stiffness) EXPECT_EQ(s, 0.0F);
}

}  // namespace
}  // namespace naokick::motion

namespace naokick::motion {
namespace {

/// Stand → a knee dip of 0.2 rad → stand, as a planned trajectory.
std::unique_ptr<JointTrajectory> kneeDip(const MotionConfig& cfg, std::size_t ticks) {
  auto t = std::make_unique<JointTrajectory>();
  for (std::size_t k = 0; k < ticks; ++k) {
    JointAngles q = cfg.stand.postureRad;
    const double s =
        std::sin(std::numbers::pi * static_cast<double>(k) / static_cast<double>(ticks - 1));
    q[lola::Joint::LKneePitch] += 0.2 * s * s;
    t->push(q);
  }
  return t;
}

TEST(MotionModule, PlaysATrajectoryOnceFromStandingAndReturnsToStanding) {
  const auto& cfg = realConfig();
  MotionModule m(realRobot(), cfg);
  Body body;
  const auto dip = kneeDip(cfg, 200);
  ASSERT_TRUE(m.joinsStand(*dip));
  Requests req{.stand = true, .stop = false, .play = dip.get()};
  ASSERT_GT(runUntil(m, body, State::Standing, 2000, {.stand = true, .stop = false}), 0);
  body.follow(m.tick(body.frame, req));
  EXPECT_EQ(m.state(), State::Playing);
  double deepest = 0.0;
  int n = 0;
  for (; n < 400 && m.state() == State::Playing; ++n) {
    const auto& cmd = m.tick(body.frame, req);
    deepest = std::max(deepest,
                       cmd.position[Joint::LKneePitch] - cfg.stand.postureRad[Joint::LKneePitch]);
    body.follow(cmd);
  }
  EXPECT_EQ(m.state(), State::Standing);
  EXPECT_EQ(n, 199) << "one pose per tick";
  EXPECT_NEAR(deepest, 0.2, 1e-3);
  EXPECT_EQ(m.playsCompleted(), 1U);
  for (int k = 0; k < 50; ++k) body.follow(m.tick(body.frame, req));
  EXPECT_EQ(m.state(), State::Standing) << "the same request is not played twice";
}

/// The dip with its middle in single support on the left, balanced by the tick or not.
std::unique_ptr<JointTrajectory> leftSupportDip(const MotionConfig& cfg, bool balanced) {
  auto t = std::make_unique<JointTrajectory>();
  const auto dip = kneeDip(cfg, 200);
  for (std::size_t k = 0; k < dip->size(); ++k)
    t->push((*dip)[k], k >= 50 && k < 150 ? Support::Left : Support::Both);
  t->setBalanced(balanced);
  return t;
}

/// The largest stance-balance correction while `t` plays, the IMU live and the torso tilted.
double balanceWhilePlaying(const JointTrajectory& t) {
  MotionModule m(realRobot(), realConfig());
  Body body;
  body.frame.gyroscope = {1e-3F, 0.0F, 0.0F};
  Requests req{.stand = true, .play = &t};
  EXPECT_GT(runUntil(m, body, State::Playing, 2000, req), 0);
  body.frame.angles = {0.05F, 0.03F};
  for (int k = 0; k < 400 && m.state() == State::Playing; ++k) body.follow(m.tick(body.frame, req));
  EXPECT_EQ(m.playsCompleted(), 1U);
  return m.balance().maxCorrectionRad();
}

TEST(MotionModule, APlayMarkedUnbalancedIsPlayedWithoutTheStanceBalance) {
  const auto& cfg = realConfig();
  EXPECT_GT(balanceWhilePlaying(*leftSupportDip(cfg, true)), 0.01);
  EXPECT_EQ(balanceWhilePlaying(*leftSupportDip(cfg, false)), 0.0);
}

TEST(MotionModule, ATrajectoryIsNotPlayedWhileStandingUpAndAPressStopsIt) {
  const auto& cfg = realConfig();
  MotionModule m(realRobot(), cfg);
  Body body;
  const auto dip = kneeDip(cfg, 300);
  Requests req{.stand = true, .stop = false, .play = dip.get()};
  body.follow(m.tick(body.frame, req));
  EXPECT_EQ(m.state(), State::StandingUp);
  ASSERT_GT(runUntil(m, body, State::Playing, 2000, req), 0);
  for (int k = 0; k < 100; ++k) body.follow(m.tick(body.frame, req));
  body.press(true);
  body.follow(m.tick(body.frame, req));
  EXPECT_EQ(m.state(), State::SittingDown);
  EXPECT_EQ(m.playsCompleted(), 0U);
  EXPECT_FALSE(m.joinsStand(JointTrajectory{}));
}

}  // namespace
}  // namespace naokick::motion

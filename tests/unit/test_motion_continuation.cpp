// A walk changed under way through the tick (motion::Requests::continuation): the module goes on
// with the new trajectory on the asked cycle, with no jump, and ignores one that comes late or
// does not join.

#include <gtest/gtest.h>

#include "following_body.hpp"
#include "naokick/walk/walk_plan.hpp"
#include "walk_fixture.hpp"

namespace naokick::motion {
namespace {

using test::realConfig;
using test::realRobot;
using Body = test::FollowingBody;

/// A forward walk of the shipped config and its continuations (walk_fixture.hpp).
struct Walks {
  const walk::test::Fixture& f = walk::test::fixture();
  walk::WalkPlan first =
      walk::planWalk(f.body(), f.walk, walk::velocityRequest(0.1, 0.0, 0.0, 4.0));
  walk::WalkPlan on(std::size_t boundary, const walk::WalkRequest& r) const {
    return walk::planWalkOn(f.body(), f.walk, first.boundaries[boundary], r);
  }
};

/// Stands, starts `w.first` and ticks `ticks` more with `req` (its `play` the first walk).
void standAndPlay(MotionModule& m, Body& body, Requests& req, int ticks) {
  ASSERT_GT(test::runUntil(m, body, State::Standing, 2000, {.stand = true}), 0);
  for (int k = 0; k < ticks; ++k) body.follow(m.tick(body.frame, req));
}

TEST(MotionContinuation, TheModuleGoesOnWithTheNewWalkOnItsCycleWithoutAJump) {
  const Walks w;
  ASSERT_TRUE(w.first.accepted) << w.first.message;
  const walk::WalkBoundary& b = w.first.boundaries[6];
  const walk::WalkPlan on = w.on(6, walk::velocityRequest(0.0, 0.05, 0.4, 3.0));
  ASSERT_TRUE(on.accepted) << on.message;
  MotionModule m(realRobot(), realConfig());
  Body body;
  Requests req{.stand = true, .play = w.first.trajectory.get()};
  standAndPlay(m, body, req, 20);
  ASSERT_EQ(m.state(), State::Playing);
  req.continuation = {w.first.trajectory.get(), b.tick, on.trajectory.get()};
  const std::uint64_t limitedBefore = m.safety().counters().rateLimited;
  while (m.playing() == w.first.trajectory.get()) {
    ASSERT_LE(m.playIndex(), b.tick) << "not past the boundary on the first walk";
    body.follow(m.tick(body.frame, req));
  }
  EXPECT_EQ(m.playing(), on.trajectory.get());
  EXPECT_EQ(m.playIndex(), 1U) << "the boundary's pose was the new walk's first";
  EXPECT_EQ(m.continuationsTaken(), 1U);
  int ticks = 0;
  for (; m.state() == State::Playing && ticks < 2000; ++ticks) body.follow(m.tick(body.frame, req));
  EXPECT_EQ(ticks + 1, static_cast<int>(on.trajectory->size()));
  EXPECT_EQ(m.state(), State::Standing);
  EXPECT_EQ(m.playsCompleted(), 1U) << "a continued walk is one play";
  EXPECT_EQ(m.safety().counters().rateLimited, limitedBefore) << "no joint faster than allowed";
  EXPECT_EQ(m.safety().counters().clamped, 0U);
}

TEST(MotionContinuation, OneThatComesLateOrDoesNotJoinIsIgnored) {
  const Walks w;
  ASSERT_TRUE(w.first.accepted) << w.first.message;
  const walk::WalkPlan late = w.on(2, walk::velocityRequest(0.05, 0.0, 0.0, 2.0));
  const walk::WalkPlan elsewhere = w.on(12, walk::velocityRequest(0.05, 0.0, 0.0, 2.0));
  ASSERT_TRUE(late.accepted && elsewhere.accepted);
  MotionModule m(realRobot(), realConfig());
  Body body;
  Requests req{.stand = true, .play = w.first.trajectory.get()};
  standAndPlay(m, body, req, static_cast<int>(w.first.boundaries[3].tick));
  req.continuation = {w.first.trajectory.get(), w.first.boundaries[2].tick, late.trajectory.get()};
  for (int k = 0; k < 10; ++k) body.follow(m.tick(body.frame, req));
  // Offered for boundary 13's cycle, the trajectory planned from boundary 12 does not join.
  req.continuation = {w.first.trajectory.get(), w.first.boundaries[13].tick,
                      elsewhere.trajectory.get()};
  for (int k = 0; k < 2000 && m.state() == State::Playing; ++k)
    body.follow(m.tick(body.frame, req));
  EXPECT_EQ(m.continuationsTaken(), 0U);
  EXPECT_EQ(m.continuationsNotJoining(), 1U);
  EXPECT_EQ(m.state(), State::Standing) << "the first walk was played to its end";
  EXPECT_EQ(m.playsCompleted(), 1U);
}

}  // namespace
}  // namespace naokick::motion

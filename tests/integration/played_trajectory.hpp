#pragma once
// Finding a planned trajectory in fakelola's recording of what naokick commanded, and checking
// that it was played command for command (the kick's and the walk's integration tests).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "loop_run.hpp"
#include "naokick/model/joint_trajectory.hpp"

namespace naokick::test {

inline double maxDifference(const lola::JointArray<float>& a, const model::JointAngles& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < lola::kJointCount; ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

/// The index of the recorded command where `traj` began, found by its pose at `anchor` (one
/// that occurs once) and then compared with every command of it (1e-5 rad, float32 on the
/// wire); the failure says which command was not the plan's.
inline ::testing::AssertionResult playedAsPlanned(const Recording& rec,
                                                  const model::JointTrajectory& traj,
                                                  std::size_t anchor, std::size_t& start) {
  std::size_t at = rec.commands.size();
  for (std::size_t k = 0; k < rec.commands.size(); ++k) {
    if (maxDifference(rec.commands[k].position, traj[anchor]) < 1e-5) {
      at = k;
      break;
    }
  }
  if (at == rec.commands.size()) {
    return ::testing::AssertionFailure() << "the pose at tick " << anchor << " was never commanded";
  }
  if (at < anchor || at - anchor + traj.size() > rec.commands.size()) {
    return ::testing::AssertionFailure() << "the trajectory does not fit around command " << at;
  }
  start = at - anchor;
  for (std::size_t i = 0; i < traj.size(); ++i) {
    if (maxDifference(rec.commands[start + i].position, traj[i]) >= 1e-5) {
      return ::testing::AssertionFailure() << "command " << i << " is not the plan's";
    }
  }
  return ::testing::AssertionSuccess();
}

}  // namespace naokick::test

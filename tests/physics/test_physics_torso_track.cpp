// The torso's record that a walk is judged by: start, end and path, a turn unwrapped.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "naokick/physics/torso_track.hpp"

namespace naokick::physics {
namespace {

Eigen::Isometry3d torsoAt(double x, double y, double yaw) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  t.translation() = Eigen::Vector3d(x, y, 0.3);
  return t;
}

TEST(TorsoTrack, StartEndAndPathWithATurnPastHalfARevolutionKeptWhole) {
  TorsoTrack t;
  EXPECT_TRUE(t.empty());
  // A quarter circle of radius 1 m in 100 steps while the torso turns 1.5 revolutions.
  constexpr int kSteps = 100;
  for (int i = 0; i <= kSteps; ++i) {
    const double a = 0.5 * std::numbers::pi * i / kSteps;
    t.add(torsoAt(std::cos(a), std::sin(a), 3.0 * std::numbers::pi * i / kSteps));
  }
  EXPECT_NEAR(t.start()[0], 1.0, 1e-12);
  EXPECT_NEAR(t.end()[1], 1.0, 1e-12);
  EXPECT_NEAR(t.pathM(), 0.5 * std::numbers::pi, 1e-3);
  EXPECT_NEAR(t.end()[2] - t.start()[2], 3.0 * std::numbers::pi, 1e-9);
}

}  // namespace
}  // namespace naokick::physics

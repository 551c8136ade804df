// The sit-down goes down a crouch whose every waypoint holds the CoM over the feet, through a
// path that keeps each joint within its speed and ends exactly on the crouch.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "motion_fixture.hpp"
#include "naokick/config/config_error.hpp"
#include "naokick/model/center_of_mass.hpp"
#include "naokick/model/forward_kinematics.hpp"
#include "naokick/model/minimum_jerk.hpp"
#include "naokick/motion/joint_motion.hpp"
#include "naokick/motion/joint_path.hpp"
#include "naokick/motion/sit_down_path.hpp"
#include "temp_config_dir.hpp"

namespace naokick::motion {
namespace {

using model::Side;

// The CoM's ground point against the centre of the feet, in {R} (soles flat at the stand).
Eigen::Vector2d comOffFeetCentreM(const JointAngles& q) {
  const Eigen::Vector3d com = model::comInRobotFrame(test::realRobot().model, q);
  const Eigen::Vector2d centre(test::realRobot().model.sole.centreInSoleM(Side::Left).x(), 0.0);
  return com.head<2>() - centre;
}

TEST(SitDownPath, EveryWaypointHoldsTheCoMOverTheFeetWithTheSolesFlatAndGoesDown) {
  const MotionConfig& c = test::realConfig();
  ASSERT_EQ(c.sit.waypointsRad.size(), 10U);
  EXPECT_EQ(c.sit.postureRad, c.sit.waypointsRad.back());
  double lastKnee = c.stand.postureRad[lola::Joint::LKneePitch];
  for (const JointAngles& q : c.sit.waypointsRad) {
    const Eigen::Vector2d off = comOffFeetCentreM(q);
    EXPECT_LT(std::abs(off.x()), 1e-6) << "the search holds x";
    EXPECT_LT(std::abs(off.y()), 0.001) << "the sit's arms are not quite mirrored";
    for (const Side side : {Side::Left, Side::Right}) {
      const Eigen::Isometry3d sole =
          model::soleInTorso(test::realRobot().model, side, model::legAngles(q, side));
      // Flat soles: the sole's z axis is the torso's z turned by the torso pitch alone.
      EXPECT_NEAR(sole.linear()(1, 2), 0.0, 1e-6);
    }
    EXPECT_GT(q[lola::Joint::LKneePitch], lastKnee) << "each waypoint lower than the last";
    lastKnee = q[lola::Joint::LKneePitch];
    for (std::size_t i = 0; i < lola::kJointCount; ++i)
      EXPECT_TRUE(test::realRobot().limits[i].contains(q[i])) << lola::kJointNames[i];
  }
  EXPECT_NEAR(c.sit.postureRad[lola::Joint::LShoulderPitch], 0.544528, 1e-9) << "the sit's arms";
}

TEST(SitDownPath, ACrouchTheLegsCannotReachIsNamed) {
  test::TempConfigDir dir;
  dir.replace("motion.yaml", "hip_height_m: 0.160", "hip_height_m: 0.080");
  try {
    loadMotionConfig(test::realRobot(), dir.path());
    FAIL() << "an unreachable crouch was accepted";
  } catch (const config::ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("motion.yaml: sit.crouch (waypoint"), std::string::npos) << what;
    EXPECT_NE(what.find("is not reachable"), std::string::npos) << what;
  }
}

TEST(JointPath, EndsOnTheLastWaypointWithinEveryJointSpeedAndStartsAtRest) {
  const MotionConfig& c = test::realConfig();
  JointPath path;
  const JointStiffness one = [] {
    JointStiffness s;
    s.fill(1.0);
    return s;
  }();
  path.start(c.stand.postureRad, c.sit.waypointsRad, 0.5, one, one, 0.0, test::realRobot().limits,
             0.9);
  JointAngles q = c.stand.postureRad;
  JointAngles last = q;
  JointStiffness s{};
  int steps = 0;
  double firstStepMax = 0.0;
  while (!path.done()) {
    path.step(q, s);
    for (std::size_t i = 0; i < lola::kJointCount; ++i) {
      const double speed = std::abs(q[i] - last[i]) / kCycleS;
      EXPECT_LE(speed, 0.9 * test::realRobot().limits[i].speedRadPerS + 1e-9)
          << lola::kJointNames[i];
      if (steps == 0) firstStepMax = std::max(firstStepMax, std::abs(q[i] - last[i]));
    }
    last = q;
    ASSERT_LT(++steps, 10000);
  }
  EXPECT_GE(path.durationS(), 0.5);
  EXPECT_LT(firstStepMax, 1e-3) << "minimum jerk: at rest at the start (full speed: 0.05)";
  for (std::size_t i = 0; i < lola::kJointCount; ++i)
    EXPECT_DOUBLE_EQ(q[i], c.sit.postureRad[i]) << lola::kJointNames[i];
}

TEST(JointPath, OneWaypointIsTheMinimumJerkMoveAtTheSlowestJointsPace) {
  const MotionConfig& c = test::realConfig();
  JointStiffness zero{};
  JointMotion move;  // one waypoint
  move.start(c.stand.postureRad, c.sit.postureRad, 0.5, zero, zero, 0.0, test::realRobot().limits,
             0.9);
  double slowest = 0.5;
  for (std::size_t i = 0; i < lola::kJointCount; ++i) {
    const double delta = std::abs(c.sit.postureRad[i] - c.stand.postureRad[i]);
    slowest = std::max(slowest, model::kMinimumJerkPeakSlope * delta /
                                    (0.9 * test::realRobot().limits[i].speedRadPerS));
  }
  EXPECT_DOUBLE_EQ(move.durationS(), std::ceil(slowest / kCycleS) * kCycleS);
  JointAngles q{};
  JointStiffness s{};
  for (int k = 1; !move.done(); ++k) {
    move.step(q, s);
    const double b = model::minimumJerk(k * kCycleS / move.durationS());
    for (std::size_t i = 0; i < lola::kJointCount; ++i) {
      ASSERT_NEAR(q[i], c.stand.postureRad[i] + b * (c.sit.postureRad[i] - c.stand.postureRad[i]),
                  1e-12);
    }
  }
}

}  // namespace
}  // namespace naokick::motion

// Centre of mass, {R}, the support-polygon test and the stand posture.

#include <gtest/gtest.h>

#include <iostream>
#include <numbers>

#include "naokick/model/center_of_mass.hpp"
#include "naokick/model/stand_posture.hpp"
#include "naokick/model/support_polygon.hpp"
#include "test_kinematics_common.hpp"

namespace naokick::model {
namespace {

using test::limits;
using test::model;

TEST(CenterOfMass, TotalMassIsTheSumOfTheTable) {
  // facts §3 in grams: torso, neck, head; 2 × arm (5 links); 2 × leg (6 links).
  const double arm = 93.04 + 157.77 + 64.83 + 77.61 + 185.33;
  const double leg = 69.81 + 140.53 + 389.68 + 301.42 + 134.16 + 171.84;
  const double expectedKg = (1049.6 + 78.42 + 659.37 + 2.0 * arm + 2.0 * leg) / 1000.0;
  std::cout << "[ mass ] total " << totalMassKg(model()) << " kg\n";
  RecordProperty("total_mass_kg", std::to_string(totalMassKg(model())));
  EXPECT_NEAR(totalMassKg(model()), expectedKg, 1e-12);
  EXPECT_NEAR(totalMassKg(model()), 5.35943, 1e-9);
}

TEST(CenterOfMass, ZeroPoseMatchesAHandSum) {
  // At zero pose every frame is a pure translation: CoM = Σ m (joint position + link CoM) / M.
  const RobotModel& m = model();
  Eigen::Vector3d sum = m.torso.massKg * m.torso.comM;
  sum += m.neck.massKg * (Eigen::Vector3d(0, 0, 0.1265) + m.neck.comM);
  sum += m.head.massKg * (Eigen::Vector3d(0, 0, 0.1265) + m.head.comM);
  for (int s = 0; s < 2; ++s) {
    const double y = s == 0 ? 1.0 : -1.0;
    const Eigen::Vector3d shoulder(0, y * 0.098, 0.100);
    const Eigen::Vector3d elbow = shoulder + Eigen::Vector3d(0.105, y * 0.015, 0);
    const Eigen::Vector3d wrist = elbow + Eigen::Vector3d(0.05595, 0, 0);
    const Eigen::Vector3d armAt[5] = {shoulder, shoulder, elbow, elbow, wrist};
    for (int i = 0; i < 5; ++i) sum += m.arm[s][i].massKg * (armAt[i] + m.arm[s][i].comM);
    const Eigen::Vector3d hip(0, y * 0.05, -0.085);
    const Eigen::Vector3d knee = hip - Eigen::Vector3d(0, 0, 0.1);
    const Eigen::Vector3d ankle = knee - Eigen::Vector3d(0, 0, 0.1029);
    const Eigen::Vector3d legAt[6] = {hip, hip, hip, knee, ankle, ankle};
    for (int i = 0; i < 6; ++i) sum += m.leg[s][i].massKg * (legAt[i] + m.leg[s][i].comM);
  }
  const Eigen::Vector3d expected = sum / totalMassKg(m);
  EXPECT_LT((comInTorso(m, JointAngles{}) - expected).norm(), 1e-12);
  // Right links are the mirror of the left: only the head's 1.46 mm y offset is left over.
  EXPECT_NEAR(expected.y(), m.head.massKg * 0.00146 / totalMassKg(m), 1e-12);
}

TEST(CenterOfMass, RobotFrameIsOnTheGroundBetweenTheSoles) {
  JointAngles q{};
  const Eigen::Isometry3d r = robotFrameInTorso(model(), q);
  EXPECT_LT((r.translation() - Eigen::Vector3d(0, 0, -0.33309)).norm(), 1e-12);
  EXPECT_LT((r.linear() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-12);
  const Eigen::Vector3d com = comInRobotFrame(model(), q);
  const Eigen::Vector3d inTorso = comInTorso(model(), q);
  EXPECT_NEAR(com.z(), inTorso.z() + 0.33309, 1e-12);
  const Eigen::Vector3d inLeft = comInSole(model(), q, Side::Left);
  EXPECT_NEAR(inLeft.y(), com.y() - 0.05, 1e-12);
}

TEST(SupportPolygon, InsideTheSoleWithAMargin) {
  const SoleOutline& sole = model().sole;
  EXPECT_TRUE(isInsideSole(sole, Side::Left, {0.0, 0.0}, 0.03));
  EXPECT_FALSE(isInsideSole(sole, Side::Left, {0.0, 0.0}, 0.04));  // inner edge is 0.038 away
  EXPECT_TRUE(isInsideSole(sole, Side::Left, {0.10, 0.04}, 0.0));
  EXPECT_FALSE(isInsideSole(sole, Side::Left, {0.12, 0.0}, 0.0));    // past the toe
  EXPECT_FALSE(isInsideSole(sole, Side::Left, {0.0, -0.045}, 0.0));  // past the inner edge
  EXPECT_TRUE(isInsideSole(sole, Side::Right, {0.0, -0.045}, 0.0));  // the right foot's outer side
  EXPECT_NEAR(soleEdgeMarginM(sole, Side::Left, sole.centreInSoleM(Side::Left)), 0.043, 1e-12);
  EXPECT_NEAR(soleEdgeMarginM(sole, Side::Right, {0.0, 0.05}), -0.012, 1e-12);
}

TEST(StandPosture, CoMIsOverTheCentreOfTheFeet) {
  const JointAngles upper = armsHangingUpperBody(limits());
  const JointAngles q = standPosture(model(), limits());
  for (std::size_t i = 0; i < q.size(); ++i) {
    EXPECT_TRUE(limits()[i].contains(q[i])) << lola::kJointNames[i] << " = " << q[i];
    if (!lola::isLegJoint(static_cast<lola::Joint>(i))) {
      EXPECT_EQ(q[i], upper[i]) << lola::kJointNames[i];
    }
  }
  const Eigen::Vector3d com = comInRobotFrame(model(), q);
  const Eigen::Vector2d feetCentre(
      model().sole.centreInSoleM(Side::Left).x() + model().stand.comForwardM, 0.0);
  const double offsetM = (com.head<2>() - feetCentre).norm();
  std::cout << "[ stand ] CoM in {R} " << com.transpose() << " m, " << offsetM * 1000.0
            << " mm from the centre of the feet\n";
  RecordProperty("stand_com_offset_mm", std::to_string(offsetM * 1000.0));
  EXPECT_LT(offsetM, 0.005);

  // The readable numbers hold: soles flat and level, feet apart, hips at the height.
  const Eigen::Isometry3d robotInTorso = robotFrameInTorso(model(), q);
  for (const Side side : {Side::Left, Side::Right}) {
    const Eigen::Isometry3d sole =
        robotInTorso.inverse(Eigen::Isometry) * soleInTorso(model(), side, legAngles(q, side));
    EXPECT_LT((sole.linear() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_NEAR(sole.translation().y(), sideSign(side) * model().stand.feetApartM / 2.0, 1e-9);
    EXPECT_NEAR(sole.translation().z(), 0.0, 1e-9);
    const Eigen::Vector3d hip = robotInTorso.inverse(Eigen::Isometry) * model().hipInTorsoM(side);
    EXPECT_NEAR(hip.z(), model().stand.hipHeightM, 1e-9);
  }
  EXPECT_NEAR(q[lola::Joint::LHipYawPitch], 0.0, 1e-12);
  EXPECT_NEAR(q[lola::Joint::LHipRoll], -q[lola::Joint::RHipRoll], 1e-9);

  // With the caller's arms (raised forward) the torso moves back to balance.
  JointAngles forward = upper;
  forward[lola::Joint::LShoulderPitch] = 0.3;
  forward[lola::Joint::RShoulderPitch] = 0.3;
  const JointAngles q2 = standPosture(model(), limits(), forward);
  EXPECT_LT((comInRobotFrame(model(), q2).head<2>() - feetCentre).norm(), 0.005);
  EXPECT_NE(q2[lola::Joint::LHipPitch], q[lola::Joint::LHipPitch]);
}

}  // namespace
}  // namespace naokick::model

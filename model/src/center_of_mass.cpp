#include "naokick/model/center_of_mass.hpp"

namespace naokick::model {

Eigen::Vector3d comInTorso(const RobotModel& m, const JointAngles& q) {
  using lola::Joint;
  Eigen::Vector3d weighted = m.torso.massKg * m.torso.comM;
  const auto head = headLinkFramesInTorso(m, q[Joint::HeadYaw], q[Joint::HeadPitch]);
  weighted += m.neck.massKg * (head[0] * m.neck.comM);
  weighted += m.head.massKg * (head[1] * m.head.comM);
  for (const Side side : {Side::Left, Side::Right}) {
    const std::size_t s = side == Side::Left ? 0 : 1;
    const auto arm = armLinkFramesInTorso(m, side, armAngles(q, side));
    for (std::size_t i = 0; i < kArmLinkCount; ++i)
      weighted += m.arm[s][i].massKg * (arm[i] * m.arm[s][i].comM);
    const auto leg = legLinkFramesInTorso(m, side, legAngles(q, side));
    for (std::size_t i = 0; i < kLegLinkCount; ++i)
      weighted += m.leg[s][i].massKg * (leg[i] * m.leg[s][i].comM);
  }
  return weighted / totalMassKg(m);
}

Eigen::Isometry3d robotFrameInTorso(const RobotModel& m, const JointAngles& q) {
  const Eigen::Isometry3d left = soleInTorso(m, Side::Left, legAngles(q, Side::Left));
  const Eigen::Isometry3d right = soleInTorso(m, Side::Right, legAngles(q, Side::Right));
  const Eigen::Vector3d z = (left.linear().col(2) + right.linear().col(2)).normalized();
  const Eigen::Vector3d meanX = left.linear().col(0) + right.linear().col(0);
  const Eigen::Vector3d x = (meanX - meanX.dot(z) * z).normalized();
  Eigen::Isometry3d r = Eigen::Isometry3d::Identity();
  r.linear().col(0) = x;
  r.linear().col(1) = z.cross(x);
  r.linear().col(2) = z;
  r.translation() = (left.translation() + right.translation()) / 2.0;
  return r;
}

Eigen::Vector3d torsoPointInRobotFrame(const RobotModel& m, const JointAngles& q,
                                       const Eigen::Vector3d& p) {
  return robotFrameInTorso(m, q).inverse(Eigen::Isometry) * p;
}

Eigen::Vector3d comInRobotFrame(const RobotModel& m, const JointAngles& q) {
  return torsoPointInRobotFrame(m, q, comInTorso(m, q));
}

Eigen::Vector3d comInSole(const RobotModel& m, const JointAngles& q, Side side) {
  return soleInTorso(m, side, legAngles(q, side)).inverse(Eigen::Isometry) * comInTorso(m, q);
}

}  // namespace naokick::model

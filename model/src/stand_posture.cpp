#include "naokick/model/stand_posture.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "naokick/config/config_error.hpp"
#include "naokick/model/center_of_mass.hpp"
#include "naokick/model/leg_ik.hpp"
#include "naokick/model/rotation.hpp"

namespace naokick::model {
namespace {

constexpr int kMaxSteps = 60;
constexpr double kComToleranceM = 1e-9;

}  // namespace

JointAngles armsHangingUpperBody(const model::JointLimits& limits) {
  using lola::Joint;
  JointAngles q{};
  q[Joint::LShoulderPitch] = std::numbers::pi / 2.0;
  q[Joint::RShoulderPitch] = std::numbers::pi / 2.0;
  for (std::size_t i = 0; i < lola::kJointCount; ++i)
    q[i] = std::clamp(q[i], limits[i].minRad, limits[i].maxRad);
  return q;
}

JointAngles standPosture(const RobotModel& m, const model::JointLimits& limits,
                         const JointAngles& upperBodyRad) {
  return postureWithComOverFeet(
      m, limits, upperBodyRad, m.stand,
      fmt::format("nao_v6.yaml: stand: hip_height_m {}", m.stand.hipHeightM));
}

JointAngles postureWithComOverFeet(const RobotModel& m, const model::JointLimits& limits,
                                   const JointAngles& upperBodyRad, const StandNumbers& st,
                                   const std::string& where) {
  // The soles in {R}: flat, yaw 0, feetApartM apart. The torso in {R}: pitched, the hips at
  // hipHeightM, shifted forward by torsoXM (searched).
  Eigen::Isometry3d soleInRobot[2] = {Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity()};
  soleInRobot[0].translation() = Eigen::Vector3d(0.0, st.feetApartM / 2.0, 0.0);
  soleInRobot[1].translation() = Eigen::Vector3d(0.0, -st.feetApartM / 2.0, 0.0);
  const double comTargetXM = m.sole.centreInSoleM(Side::Left).x() + st.comForwardM;

  JointAngles q = upperBodyRad;
  double torsoXM = 0.0;
  for (int step = 0; step < kMaxSteps; ++step) {
    Eigen::Isometry3d torsoInRobot = Eigen::Isometry3d::Identity();
    torsoInRobot.linear() = rotY(st.torsoPitchRad);
    torsoInRobot.translation() =
        Eigen::Vector3d(torsoXM, 0.0, st.hipHeightM + m.hipOffsetZM * std::cos(st.torsoPitchRad));
    const Eigen::Isometry3d robotInTorso = torsoInRobot.inverse(Eigen::Isometry);
    const LegsIkResult legs = solveLegsIk(m, limits, robotInTorso * soleInRobot[0],
                                          robotInTorso * soleInRobot[1], Side::Left);
    if (!legs.reachable()) {
      const LegIkResult& bad = legs.supportLeg.reachable() ? legs.otherLeg : legs.supportLeg;
      const Side badSide = legs.supportLeg.reachable() ? Side::Right : Side::Left;
      throw config::ConfigError(
          fmt::format("{} with the torso {:.4f} m forward is not reachable: {}", where, torsoXM,
                      describe(bad, badSide)));
    }
    legs.writeTo(q);
    const double errorM = comInRobotFrame(m, q).x() - comTargetXM;
    if (std::abs(errorM) < kComToleranceM) return q;
    torsoXM -=
        errorM;  // the torso carries most of the mass: a contraction, converges in a few steps
  }
  throw config::ConfigError(where + ": the CoM search did not converge");
}

JointAngles standPosture(const RobotModel& m, const model::JointLimits& limits) {
  return standPosture(m, limits, armsHangingUpperBody(limits));
}

JointAngles readUpperBody(const config::YamlNode& section, const std::string& key,
                          const JointLimits& limits) {
  const config::YamlNode m = section.child(key);
  for (const auto& name : m.keys()) {
    const auto joint = lola::jointFromName(name);
    if (!joint) m.fail(fmt::format("unknown joint '{}'", name));
    if (lola::isLegJoint(*joint)) {
      m.fail(fmt::format(
          "{} is a leg joint: the legs come from leg IK (the stand numbers in nao_v6.yaml, the "
          "sit's crouch)",
          name));
    }
  }
  JointAngles q{};
  for (std::size_t i = 0; i < lola::kJointCount; ++i) {
    if (lola::isLegJoint(static_cast<lola::Joint>(i))) continue;
    q[i] = m.number(std::string(lola::kJointNames[i]));
    if (!limits[i].contains(q[i])) {
      m.fail(fmt::format("{} = {} rad is outside its limits [{}, {}]", lola::kJointNames[i], q[i],
                         limits[i].minRad, limits[i].maxRad));
    }
  }
  return q;
}

}  // namespace naokick::model

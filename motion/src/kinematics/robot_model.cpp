#include "naokick/motion/kinematics/robot_model.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string>

#include "naokick/config/yaml_reader.hpp"

namespace naokick::motion::kinematics {
namespace {

using config::YamlNode;

/// A list of three finite numbers, e.g. `com_m: [0.01, 0, -0.02]`.
Eigen::Vector3d vector3(const YamlNode& parent, const std::string& key) {
  const std::vector<double> v = parent.numbers(key, 3);
  return {v[0], v[1], v[2]};
}

/// A configured axis, normalised, that must be the one the FK/IK are written for.
Eigen::Vector3d axis(const YamlNode& axes, const std::string& key,
                     const Eigen::Vector3d& expected) {
  const Eigen::Vector3d v = vector3(axes, key);
  if (v.norm() < 1e-6) axes.child(key).fail("is not a direction (zero length)");
  const Eigen::Vector3d u = v.normalized();
  if ((u - expected).norm() > 1e-3) {
    axes.child(key).fail(fmt::format(
        "({}, {}, {}): the analytic kinematics are written for ({:.4f}, {:.4f}, {:.4f})", v.x(),
        v.y(), v.z(), expected.x(), expected.y(), expected.z()));
  }
  return u;
}

LinkMass link(const YamlNode& masses, const std::string& key) {
  const YamlNode l = masses.child(key);
  LinkMass m;
  m.massKg = l.number("mass_kg", 0.0, 5.0);
  m.comM = vector3(l, "com_m");
  if (m.comM.norm() > 0.3)
    l.child("com_m").fail("is more than 0.3 m from its joint: not in metres?");
  return m;
}

LinkMass mirrored(LinkMass m) {
  m.comM.y() = -m.comM.y();
  return m;
}

}  // namespace

double totalMassKg(const RobotModel& model) {
  double sum = model.torso.massKg + model.neck.massKg + model.head.massKg;
  for (const auto& side : model.arm) {
    for (const LinkMass& l : side) sum += l.massKg;
  }
  for (const auto& side : model.leg) {
    for (const LinkMass& l : side) sum += l.massKg;
  }
  return sum;
}

RobotModel loadRobotModel(const std::filesystem::path& file) {
  const YamlNode root = YamlNode::load(file);
  RobotModel m;

  const YamlNode links = root.child("links");
  m.hipOffsetYM = links.number("hip_offset_y_m", 0.01, 0.2);
  m.hipOffsetZM = links.number("hip_offset_z_m", 0.01, 0.3);
  m.thighLengthM = links.number("thigh_length_m", 0.01, 0.5);
  m.tibiaLengthM = links.number("tibia_length_m", 0.01, 0.5);
  m.footHeightM = links.number("foot_height_m", 0.0, 0.2);
  m.neckOffsetZM = links.number("neck_offset_z_m", 0.0, 0.3);
  m.shoulderOffsetYM = links.number("shoulder_offset_y_m", 0.0, 0.3);
  m.shoulderOffsetZM = links.number("shoulder_offset_z_m", 0.0, 0.3);
  m.upperArmLengthM = links.number("upper_arm_length_m", 0.0, 0.3);
  m.elbowOffsetYM = links.number("elbow_offset_y_m", 0.0, 0.1);
  m.lowerArmLengthM = links.number("lower_arm_length_m", 0.0, 0.3);
  m.handOffsetXM = links.number("hand_offset_x_m", 0.0, 0.3);
  m.handOffsetZM = links.number("hand_offset_z_m", -0.1, 0.1);

  const YamlNode cameras = root.child("cameras");
  for (auto [key, mount] : {std::pair{"top", &m.topCamera}, std::pair{"bottom", &m.bottomCamera}}) {
    const YamlNode c = cameras.child(key);
    mount->xM = c.number("x_m", -0.2, 0.2);
    mount->zM = c.number("z_m", -0.2, 0.2);
    mount->pitchDownRad = c.number("pitch_down_rad", -1.6, 1.6);
  }

  const YamlNode axes = root.child("axes");
  const double h = std::sqrt(0.5);
  m.hipYawPitchAxis[0] = axis(axes, "LHipYawPitch", {0.0, h, -h});
  m.hipYawPitchAxis[1] = axis(axes, "RHipYawPitch", {0.0, h, h});
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d y = Eigen::Vector3d::UnitY();
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  axis(axes, "HipRoll", x);
  axis(axes, "HipPitch", y);
  axis(axes, "KneePitch", y);
  axis(axes, "AnklePitch", y);
  axis(axes, "AnkleRoll", x);
  axis(axes, "HeadYaw", z);
  axis(axes, "HeadPitch", y);
  axis(axes, "ShoulderPitch", y);
  axis(axes, "ShoulderRoll", z);
  axis(axes, "ElbowYaw", x);
  axis(axes, "ElbowRoll", z);
  axis(axes, "WristYaw", x);

  const YamlNode masses = root.child("masses");
  m.torso = link(masses, "torso");
  m.neck = link(masses, "neck");
  m.head = link(masses, "head");
  const char* armLinks[kArmLinkCount] = {"shoulder", "biceps", "elbow", "forearm", "hand"};
  for (std::size_t i = 0; i < kArmLinkCount; ++i) {
    m.arm[0][i] = link(masses, armLinks[i]);
    m.arm[1][i] = mirrored(m.arm[0][i]);
  }
  const char* legLinks[kLegLinkCount] = {"pelvis", "hip", "thigh", "tibia", "ankle", "foot"};
  for (std::size_t i = 0; i < kLegLinkCount; ++i) {
    m.leg[0][i] = link(masses, legLinks[i]);
    m.leg[1][i] = mirrored(m.leg[0][i]);
  }

  const YamlNode sole = root.child("sole");
  m.sole.frontM = sole.number("front_m", 0.0, 0.3);
  m.sole.backM = sole.number("back_m", 0.0, 0.3);
  m.sole.innerM = sole.number("inner_m", 0.0, 0.2);
  m.sole.outerM = sole.number("outer_m", 0.0, 0.2);

  const YamlNode stand = root.child("stand");
  const double legM = m.thighLengthM + m.tibiaLengthM + m.footHeightM;
  m.stand.hipHeightM = stand.number("hip_height_m", m.footHeightM, legM);
  m.stand.feetApartM = stand.number("feet_apart_m", 0.0, 0.4);
  m.stand.torsoPitchRad = stand.number("torso_pitch_rad", -0.8, 0.8);
  m.stand.comForwardM = stand.number("com_forward_m", -0.1, 0.1);
  return m;
}

}  // namespace naokick::motion::kinematics

#include "naokick/model/robot_model.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <string>

#include "naokick/config/yaml_reader.hpp"

namespace naokick::model {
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

/// `inertia_kgm2: [ixx, ixy, ixz, iyy, iyz, izz]` (the URDF's order), about the CoM: a
/// physical tensor (positive principal moments, each at most the sum of the other two).
Eigen::Matrix3d inertia(const YamlNode& link) {
  const std::vector<double> v = link.numbers("inertia_kgm2", 6);
  Eigen::Matrix3d i;
  i << v[0], v[1], v[2], v[1], v[3], v[4], v[2], v[4], v[5];
  const Eigen::Vector3d p = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(i).eigenvalues();
  if (!(p.minCoeff() > 0.0) || p.maxCoeff() > 1.0)
    link.child("inertia_kgm2").fail("is not an inertia: principal moments must be in (0, 1] kg·m²");
  if (p(2) > (p(0) + p(1)) * (1.0 + 1e-9))
    link.child("inertia_kgm2").fail("is not an inertia: a principal moment exceeds the other two");
  return i;
}

LinkMass link(const YamlNode& masses, const std::string& key) {
  const YamlNode l = masses.child(key);
  LinkMass m;
  m.massKg = l.positive("mass_kg", 5.0);  // every link of a NAO weighs something
  m.comM = vector3(l, "com_m");
  if (m.comM.norm() > 0.3)
    l.child("com_m").fail("is more than 0.3 m from its joint: not in metres?");
  if (l.has("inertia_kgm2")) m.inertiaKgM2 = inertia(l);
  return m;
}

/// The right side's link from the left's: y negated, so the tensor's xy and yz change sign.
LinkMass mirrored(LinkMass m) {
  m.comM.y() = -m.comM.y();
  if (m.inertiaKgM2) {
    const Eigen::Matrix3d flip = Eigen::Vector3d(1.0, -1.0, 1.0).asDiagonal();
    m.inertiaKgM2 = flip * *m.inertiaKgM2 * flip;
  }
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

namespace {

void loadLinks(const YamlNode& links, RobotModel& m) {
  m.hipOffsetYM = links.number("hip_offset_y_m", 0.01, 0.2);
  m.hipOffsetZM = links.number("hip_offset_z_m", 0.01, 0.3);
  m.thighLengthM = links.number("thigh_length_m", 0.01, 0.5);
  m.tibiaLengthM = links.number("tibia_length_m", 0.01, 0.5);
  m.footHeightM = links.positive("foot_height_m", 0.2);
  m.neckOffsetZM = links.positive("neck_offset_z_m", 0.3);
  m.shoulderOffsetYM = links.positive("shoulder_offset_y_m", 0.3);
  m.shoulderOffsetZM = links.positive("shoulder_offset_z_m", 0.3);
  m.upperArmLengthM = links.positive("upper_arm_length_m", 0.3);
  m.elbowOffsetYM = links.number("elbow_offset_y_m", 0.0, 0.1);
  m.lowerArmLengthM = links.positive("lower_arm_length_m", 0.3);
  m.handOffsetXM = links.number("hand_offset_x_m", 0.0, 0.3);
  m.handOffsetZM = links.number("hand_offset_z_m", -0.1, 0.1);
}

void loadCameras(const YamlNode& cameras, RobotModel& m) {
  for (auto [key, mount] : {std::pair{"top", &m.topCamera}, std::pair{"bottom", &m.bottomCamera}}) {
    const YamlNode c = cameras.child(key);
    mount->xM = c.number("x_m", -0.2, 0.2);
    mount->zM = c.number("z_m", -0.2, 0.2);
    mount->pitchDownRad = c.number("pitch_down_rad", -1.6, 1.6);
  }
}

/// The axes the IK is written for are checked, not read: only HipYawPitch's may differ.
void loadAxes(const YamlNode& axes, RobotModel& m) {
  const double h = std::sqrt(0.5);
  m.hipYawPitchAxis[0] = axis(axes, "LHipYawPitch", {0.0, h, -h});
  m.hipYawPitchAxis[1] = axis(axes, "RHipYawPitch", {0.0, h, h});
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d y = Eigen::Vector3d::UnitY();
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  for (const auto& [name, expected] :
       {std::pair{"HipRoll", x}, std::pair{"HipPitch", y}, std::pair{"KneePitch", y},
        std::pair{"AnklePitch", y}, std::pair{"AnkleRoll", x}, std::pair{"HeadYaw", z},
        std::pair{"HeadPitch", y}, std::pair{"ShoulderPitch", y}, std::pair{"ShoulderRoll", z},
        std::pair{"ElbowYaw", x}, std::pair{"ElbowRoll", z}, std::pair{"WristYaw", x}}) {
    axis(axes, name, expected);
  }
}

void loadMasses(const YamlNode& masses, RobotModel& m) {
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
}

void loadSoleAndStand(const YamlNode& sole, const YamlNode& stand, RobotModel& m) {
  m.sole.frontM = sole.positive("front_m", 0.3);
  m.sole.backM = sole.positive("back_m", 0.3);
  m.sole.innerM = sole.positive("inner_m", 0.2);
  m.sole.outerM = sole.positive("outer_m", 0.2);
  const double legM = m.thighLengthM + m.tibiaLengthM + m.footHeightM;
  m.stand.hipHeightM = stand.number("hip_height_m", m.footHeightM, legM);
  m.stand.feetApartM = stand.number("feet_apart_m", 0.0, 0.4);
  m.stand.torsoPitchRad = stand.number("torso_pitch_rad", -0.8, 0.8);
  m.stand.comForwardM = stand.number("com_forward_m", -0.1, 0.1);
}

/// Point i of a list of [x_m, y_m] pairs, finite.
Eigen::Vector2d pointOf(const YamlNode& list, std::size_t i) {
  const YAML::Node p = list.node()[i];
  if (!p.IsSequence() || p.size() != 2)
    list.fail(fmt::format("point {} is not a pair [x_m, y_m]", i));
  Eigen::Vector2d v;
  for (std::size_t j = 0; j < 2; ++j) {
    try {
      v[static_cast<Eigen::Index>(j)] = p[j].as<double>();
    } catch (const YAML::Exception&) {
      list.fail(fmt::format("point {} element {} is not a number", i, j));
    }
  }
  if (!v.allFinite()) list.fail(fmt::format("point {} is not finite", i));
  return v;
}

/// The left foot's four FSRs, FL FR RL RR: front ahead of rear, left of right.
FsrLayout loadFsrLayout(const YamlNode& fsr) {
  const YamlNode list = fsr.child("left_foot_xy_m");
  if (!list.node().IsSequence() || list.node().size() != 4) {
    list.fail("is not a list of 4 [x_m, y_m] points (FrontLeft, FrontRight, RearLeft, RearRight)");
  }
  FsrLayout l;
  for (std::size_t i = 0; i < 4; ++i) {
    l.leftFootXyM[i] = pointOf(list, i);
    if (l.leftFootXyM[i].cwiseAbs().maxCoeff() > 0.15) {
      list.fail(fmt::format("point {} is not under a NAO foot: not in metres?", i));
    }
  }
  const auto& p = l.leftFootXyM;
  if (!(p[0].x() > p[2].x() && p[1].x() > p[3].x() && p[0].y() > p[1].y() && p[2].y() > p[3].y())) {
    list.fail("the front sensors must lie ahead of the rear ones and the left of the right ones");
  }
  return l;
}

std::vector<Eigen::Vector2d> frontPoints(const YamlNode& list) {
  if (!list.node().IsSequence()) list.fail("is not a list of [x_m, y_m] points");
  std::vector<Eigen::Vector2d> points;
  for (std::size_t i = 0; i < list.node().size(); ++i) {
    const Eigen::Vector2d v = pointOf(list, i);
    // The contour is a few centimetres ahead of and beside the ankle: anything else is not metres.
    if (v.x() < -0.05 || v.x() > 0.25 || std::abs(v.y()) > 0.1) {
      list.fail(fmt::format("point {} ({}, {}) is not on a NAO foot's front: not in metres?", i,
                            v.x(), v.y()));
    }
    points.push_back(v);
  }
  return points;
}

FootFront loadFootFront(const YamlNode& front) {
  FootFront f;
  f.degree = front.integer("degree", 1, 8);
  f.pointsInRightSoleM = frontPoints(front.child("points_in_right_sole_m"));
  FootContourFit fit = fitFootContour(f.pointsInRightSoleM, f.degree);
  if (!fit.ok()) front.child("points_in_right_sole_m").fail("cannot be fitted: " + fit.message);
  f.contour = std::move(fit.contour);
  return f;
}

}  // namespace

RobotModel loadRobotModel(const std::filesystem::path& file) {
  return readRobotModel(YamlNode::load(file));
}

RobotModel readRobotModel(const YamlNode& root) {
  RobotModel m;
  loadLinks(root.child("links"), m);
  loadCameras(root.child("cameras"), m);
  loadAxes(root.child("axes"), m);
  loadMasses(root.child("masses"), m);
  loadSoleAndStand(root.child("sole"), root.child("stand"), m);
  m.fsr = loadFsrLayout(root.child("fsr"));
  m.motors = readMotors(root.child("motors"));
  m.footFront = loadFootFront(root.child("foot_front"));
  return m;
}

}  // namespace naokick::model

#include "naokick/physics/nao_mjcf.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace naokick::physics {

namespace {

using lola::Joint;
using model::LinkMass;
using model::Side;
using model::sideSign;

std::string vec(const Eigen::Vector3d& v) {
  return fmt::format("{:.6g} {:.6g} {:.6g}", v.x(), v.y(), v.z());
}

/// <inertial> of a link: its mass at its CoM and its inertia tensor (nao_v6.yaml, the URDF's);
/// where the model has none, the estimate of a solid box of half-extents h.
std::string inertial(const LinkMass& link, const Eigen::Vector3d& h) {
  const double m = link.massKg;
  if (link.inertiaKgM2) {
    const Eigen::Matrix3d& i = *link.inertiaKgM2;
    // MuJoCo's order: ixx iyy izz ixy ixz iyz.
    return fmt::format(
        R"(<inertial pos="{}" mass="{:.6g}" fullinertia="{:.6g} {:.6g} {:.6g} {:.6g} {:.6g} {:.6g}"/>)",
        vec(link.comM), m, i(0, 0), i(1, 1), i(2, 2), i(0, 1), i(0, 2), i(1, 2));
  }
  const Eigen::Vector3d i{m * (h.y() * h.y() + h.z() * h.z()) / 3.0,
                          m * (h.x() * h.x() + h.z() * h.z()) / 3.0,
                          m * (h.x() * h.x() + h.y() * h.y()) / 3.0};
  return fmt::format(R"(<inertial pos="{}" mass="{:.6g}" diaginertia="{}"/>)", vec(link.comM), m,
                     vec(i));
}

class Writer {
 public:
  explicit Writer(const MjcfInputs& in) : in_(in) {}

  std::string scene() {
    out_ += R"(<mujoco model="naokick NAO v6">
  <compiler angle="radian" autolimits="true"/>
)";
    out_ += fmt::format(
        R"(  <option timestep="{:.6g}" gravity="0 0 -{:.6g}" integrator="implicit" cone="elliptic" impratio="{:.6g}"/>
)",
        in_.physics.timestepS, kGravityMps2, in_.physics.frictionImpedanceRatio);
    out_ += "  <asset>\n";
    footMesh(Side::Left);
    footMesh(Side::Right);
    out_ += "  </asset>\n  <worldbody>\n";
    out_ += fmt::format(
        R"(    <geom name="{}" type="plane" size="5 5 0.1" contype="1" conaffinity="5" condim="3" friction="{:.6g} 0.005 0" solref="{:.6g} 1"/>
)",
        kFloorGeom, in_.physics.groundFriction, in_.physics.contactTimeConstS);
    ball();
    robot();
    out_ += "  </worldbody>\n";
    footBallContacts();
    equality();
    actuators();
    sensors();
    out_ += "</mujoco>\n";
    return out_;
  }

 private:
  void line(int depth, const std::string& text) {
    out_.append(static_cast<std::size_t>(2 * depth), ' ');
    out_ += text;
    out_ += '\n';
  }

  void joint(int depth, const char* name, Joint j, const Eigen::Vector3d& axis) {
    const auto& l = in_.limits[static_cast<std::size_t>(j)];
    line(
        depth,
        fmt::format(
            R"(<joint name="{}" axis="{}" range="{:.6g} {:.6g}" armature="{:.6g}" damping="{:.6g}"/>)",
            name, vec(axis), l.minRad, l.maxRad, in_.robot.motors.of(j).reflectedInertiaKgM2,
            in_.physics.jointDampingNms));
  }

  void joint(int depth, Joint j, const Eigen::Vector3d& axis) {
    joint(depth, std::string(lola::name(j)).c_str(), j, axis);
  }

  /// A link's visual/collision capsule from a to b, class 4 (floor and ball only).
  void capsule(int depth, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r) {
    line(
        depth,
        fmt::format(
            R"(<geom type="capsule" fromto="{} {}" size="{:.6g}" contype="4" conaffinity="0" mass="0"/>)",
            vec(a), vec(b), r));
  }

  void ball() {
    const double r = in_.physics.ballRadiusM;
    const double m = in_.physics.ballMassKg;
    const double i = PhysicsConfig::kBallInertiaRatio * m * r * r;  // thin-walled
    // condim 6 (with the floor's 3 MuJoCo takes the larger): rolling friction acts only then.
    // The floor has none of its own, so the contact's (the larger of the two) is the ball's.
    line(2, fmt::format(R"(<body name="{}" pos="0.15 -0.05 {:.6g}">)", kBallBody, r));
    line(3, R"(<freejoint name="ball"/>)");
    line(3,
         fmt::format(R"(<inertial pos="0 0 0" mass="{:.6g}" diaginertia="{:.6g} {:.6g} {:.6g}"/>)",
                     m, i, i, i));
    line(
        3,
        fmt::format(
            R"(<geom name="{}" type="sphere" size="{:.6g}" contype="3" conaffinity="7" condim="6" friction="{:.6g} {:.6g} {:.6g}" rgba="0.9 0.1 0.1 1"/>)",
            kBallGeom, r, in_.physics.ballSlidingFriction, in_.physics.ballRollingFrictionM(),
            in_.physics.ballRollingFrictionM()));
    line(2, "</body>");
  }

  void robot() {
    const auto& rm = in_.robot;
    line(2, fmt::format(R"(<body name="{}" pos="0 0 0.33">)", kTorsoBody));
    line(3, R"(<freejoint name="root"/>)");
    line(3, inertial(rm.torso, {0.045, 0.06, 0.08}));
    line(
        3,
        R"(<geom type="box" pos="-0.01 0 0.035" size="0.045 0.06 0.085" contype="4" conaffinity="0" mass="0" rgba="0.8 0.8 0.8 1"/>)");
    line(3, fmt::format(R"(<site name="accelerometer" pos="{}"/>)",
                        vec(in_.physics.accelerometerInTorsoM)));
    line(3,
         fmt::format(R"(<site name="gyrometer" pos="{}"/>)", vec(in_.physics.gyrometerInTorsoM)));
    head();
    arm(Side::Left);
    arm(Side::Right);
    leg(Side::Left);
    leg(Side::Right);
    line(2, "</body>");
  }

  void head() {
    const auto& rm = in_.robot;
    line(3, fmt::format(R"(<body name="neck" pos="0 0 {:.6g}">)", rm.neckOffsetZM));
    joint(4, Joint::HeadYaw, Eigen::Vector3d::UnitZ());
    line(4, inertial(rm.neck, {0.015, 0.015, 0.02}));
    line(4, R"(<body name="head">)");
    joint(5, Joint::HeadPitch, Eigen::Vector3d::UnitY());
    line(5, inertial(rm.head, {0.05, 0.06, 0.05}));
    line(
        5,
        R"(<geom type="sphere" pos="0 0 0.055" size="0.06" contype="4" conaffinity="0" mass="0" rgba="0.8 0.8 0.8 1"/>)");
    line(4, "</body>");
    line(3, "</body>");
  }

  void arm(Side side) {
    const auto& rm = in_.robot;
    const double s = sideSign(side);
    const bool left = side == Side::Left;
    const auto& links = rm.arm[left ? 0 : 1];
    const char* p = left ? "L" : "R";
    line(3, fmt::format(R"(<body name="{}Shoulder" pos="0 {:.6g} {:.6g}">)", p,
                        s * rm.shoulderOffsetYM, rm.shoulderOffsetZM));
    joint(4, left ? Joint::LShoulderPitch : Joint::RShoulderPitch, Eigen::Vector3d::UnitY());
    line(4, inertial(links[0], {0.02, 0.02, 0.02}));
    line(4, fmt::format(R"(<body name="{}Biceps">)", p));
    joint(5, left ? Joint::LShoulderRoll : Joint::RShoulderRoll, Eigen::Vector3d::UnitZ());
    line(5, inertial(links[1], {0.05, 0.025, 0.025}));
    capsule(5, {0.0, 0.0, 0.0}, {rm.upperArmLengthM, s * rm.elbowOffsetYM, 0.0}, 0.025);
    line(5, fmt::format(R"(<body name="{}Elbow" pos="{:.6g} {:.6g} 0">)", p, rm.upperArmLengthM,
                        s * rm.elbowOffsetYM));
    joint(6, left ? Joint::LElbowYaw : Joint::RElbowYaw, Eigen::Vector3d::UnitX());
    line(6, inertial(links[2], {0.02, 0.02, 0.02}));
    line(6, fmt::format(R"(<body name="{}Forearm">)", p));
    joint(7, left ? Joint::LElbowRoll : Joint::RElbowRoll, Eigen::Vector3d::UnitZ());
    line(7, inertial(links[3], {0.03, 0.02, 0.02}));
    capsule(7, {0.0, 0.0, 0.0}, {rm.lowerArmLengthM, 0.0, 0.0}, 0.02);
    line(7, fmt::format(R"(<body name="{}Hand" pos="{:.6g} 0 0">)", p, rm.lowerArmLengthM));
    joint(8, left ? Joint::LWristYaw : Joint::RWristYaw, Eigen::Vector3d::UnitX());
    line(8, inertial(links[4], {0.04, 0.02, 0.02}));
    capsule(8, {0.0, 0.0, 0.0}, {rm.handOffsetXM, 0.0, rm.handOffsetZM}, 0.02);
    for (int d = 7; d >= 3; --d) line(d, "</body>");
  }

  void leg(Side side) {
    const auto& rm = in_.robot;
    const bool left = side == Side::Left;
    const auto& links = rm.leg[left ? 0 : 1];
    const char* p = left ? "L" : "R";
    line(3, fmt::format(R"(<body name="{}Pelvis" pos="{}">)", p, vec(rm.hipInTorsoM(side))));
    if (left) {
      joint(4, Joint::LHipYawPitch, rm.hipYawPitchAxisOf(side));
    } else {
      joint(4, kRightHipYawPitchJoint, Joint::LHipYawPitch, rm.hipYawPitchAxisOf(side));
    }
    line(4, inertial(links[0], {0.02, 0.02, 0.02}));
    line(4, fmt::format(R"(<body name="{}Hip">)", p));
    joint(5, left ? Joint::LHipRoll : Joint::RHipRoll, Eigen::Vector3d::UnitX());
    line(5, inertial(links[1], {0.025, 0.02, 0.025}));
    line(5, fmt::format(R"(<body name="{}Thigh">)", p));
    joint(6, left ? Joint::LHipPitch : Joint::RHipPitch, Eigen::Vector3d::UnitY());
    line(6, inertial(links[2], {0.03, 0.03, 0.05}));
    capsule(6, {0.0, 0.0, -0.02}, {0.0, 0.0, -rm.thighLengthM + 0.02}, 0.03);
    line(6, fmt::format(R"(<body name="{}Tibia" pos="0 0 {:.6g}">)", p, -rm.thighLengthM));
    joint(7, left ? Joint::LKneePitch : Joint::RKneePitch, Eigen::Vector3d::UnitY());
    line(7, inertial(links[3], {0.025, 0.025, 0.05}));
    capsule(7, {0.0, 0.0, -0.02}, {0.0, 0.0, -rm.tibiaLengthM + 0.02}, 0.025);
    line(7, fmt::format(R"(<body name="{}Ankle" pos="0 0 {:.6g}">)", p, -rm.tibiaLengthM));
    joint(8, left ? Joint::LAnklePitch : Joint::RAnklePitch, Eigen::Vector3d::UnitY());
    line(8, inertial(links[4], {0.02, 0.02, 0.02}));
    line(8, fmt::format(R"(<body name="{}Foot">)", p));
    joint(9, left ? Joint::LAnkleRoll : Joint::RAnkleRoll, Eigen::Vector3d::UnitX());
    line(9, inertial(links[5], {0.08, 0.043, 0.015}));
    foot(9, side);
    for (int d = 8; d >= 3; --d) line(d, "</body>");
  }

  /// The sole: a thin box on the outline (front cut back to kSoleBoxFrontM), and the front: the
  /// contour mesh. Both in the AnkleRoll frame, the sole at z = −footHeight.
  void foot(int depth, Side side) {
    const auto& sole = in_.robot.sole;
    const double s = sideSign(side);
    const double zSole = -in_.robot.footHeightM;
    const double thick = 0.006;
    const double yOuter = s * sole.outerM;
    const double yInner = -s * sole.innerM;
    const Eigen::Vector3d centre{(kSoleBoxFrontM - sole.backM) / 2.0, (yOuter + yInner) / 2.0,
                                 zSole + thick / 2.0};
    const Eigen::Vector3d half{(kSoleBoxFrontM + sole.backM) / 2.0,
                               (sole.outerM + sole.innerM) / 2.0, thick / 2.0};
    line(
        depth,
        fmt::format(
            R"(<geom name="{}" type="box" pos="{}" size="{}" contype="1" conaffinity="1" condim="3" mass="0" solref="{:.6g} 1" rgba="0.3 0.3 0.3 1"/>)",
            side == Side::Left ? kLeftSoleGeom : kRightSoleGeom, vec(centre), vec(half),
            in_.physics.contactTimeConstS));
    line(
        depth,
        fmt::format(
            R"(<geom name="{}Front" type="mesh" mesh="{}FootFront" contype="0" conaffinity="0" mass="0" rgba="0.9 0.9 0.9 1"/>)",
            side == Side::Left ? "L" : "R", side == Side::Left ? "L" : "R"));
  }

  /// The front of the foot: the contour x = f(y) between its fitted ends, closed behind by the
  /// sole outline, extruded from the sole up by contourHeightM. MuJoCo takes the convex hull;
  /// the contour is convex (f″ < 0 over its range for the paper's (8)).
  void footMesh(Side side) {
    const auto range = model::contourRange(in_.contour, side);
    if (!(range.maxM > range.minM)) throw std::invalid_argument("foot contour: empty range of y");
    const double zSole = -in_.robot.footHeightM;
    std::string vertices;
    const auto add = [&](double x, double y) {
      for (const double z : {zSole + 0.002, zSole + in_.contourHeightM})
        vertices += fmt::format("{:.6g} {:.6g} {:.6g}  ", x, y, z);
    };
    // The hull is flat between samples and a ball on a facet gets the facet's normal: 24
    // samples (2.9 mm facets) turned the contact normal by up to 1.5° from the contour's, 240
    // by 0.13° (MuJoCo's MPR collision is itself good to about 0.1°). PhysicsFootFront.
    constexpr int kSamples = 240;
    for (int k = 0; k <= kSamples; ++k) {
      const double y = range.minM + (range.maxM - range.minM) * k / kSamples;
      add(model::evaluateContour(in_.contour, side, y).xSoleM, y);
    }
    // Behind the contour's ends, far enough back that the hull's sides are the contour's.
    const double xBack = 0.030;
    add(xBack, range.minM);
    add(xBack, range.maxM);
    out_ += fmt::format(R"(    <mesh name="{}FootFront" vertex="{}"/>
)",
                        side == Side::Left ? "L" : "R", vertices);
  }

  /// The foot fronts touch only the ball, through explicit pairs: a kick is an impact of hard
  /// plastic on a hard plastic ball, milliseconds long, where MuJoCo's default 0.02 s contact
  /// would let the foot push the ball along for tens of milliseconds (and steer it as it goes).
  void footBallContacts() {
    const auto& p = in_.physics;
    out_ += "  <contact>\n";
    for (const char* front : {"LFront", "RFront"}) {
      out_ += fmt::format(
          R"(    <pair geom1="{}" geom2="{}" condim="3" friction="{:.6g} {:.6g} 0.005 0.0001 0.0001" solref="{:.6g} {:.6g}"/>
)",
          kBallGeom, front, p.footBallFriction, p.footBallFriction, p.footBallContactTimeS(),
          p.footBallDampingRatio());
    }
    out_ += "  </contact>\n";
  }

  void equality() {
    out_ += fmt::format(R"(  <equality>
    <joint joint1="{}" joint2="LHipYawPitch" polycoef="0 1 0 0 0"/>
  </equality>
)",
                        kRightHipYawPitchJoint);
  }

  /// One torque motor per LoLA joint (the servo law is computed each step: servo.hpp).
  void actuators() {
    out_ += "  <actuator>\n";
    for (std::size_t i = 0; i < lola::kJointCount; ++i) {
      const auto j = static_cast<Joint>(i);
      if (j == Joint::LHand || j == Joint::RHand) continue;  // no hand joints in the model
      const double t = in_.robot.motors.of(j).stallTorqueNm;
      out_ += fmt::format(R"(    <motor name="{0}" joint="{0}" ctrlrange="{1:.6g} {2:.6g}"/>
)",
                          lola::name(j), -t, t);
    }
    out_ += "  </actuator>\n";
  }

  void sensors() {
    out_ += fmt::format(R"(  <sensor>
    <accelerometer name="{}" site="accelerometer"/>
    <gyro name="{}" site="gyrometer"/>
  </sensor>
)",
                        kAccelerometerSensor, kGyroSensor);
  }

  const MjcfInputs& in_;
  std::string out_;
};

}  // namespace

std::string naoMjcf(const MjcfInputs& in) { return Writer(in).scene(); }

}  // namespace naokick::physics

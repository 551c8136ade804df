#pragma once
// The NAO v6 robot model: link offsets, the hip-yaw-pitch axes, link masses, the sole outline,
// the foot's front contour and the stand numbers, from config/nao_v6.yaml. A const value loaded
// once; the kinematics functions are free functions over it. Joint limits stay in
// model::JointLimits (joints.yaml).

#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <optional>

#include "naokick/config/yaml_reader.hpp"
#include "naokick/model/foot_contour.hpp"
#include "naokick/model/motors.hpp"
#include "naokick/model/side.hpp"

namespace naokick::model {

struct CameraMount {
  double xM = 0.0;  // from the HeadPitch frame
  double zM = 0.0;
  double pitchDownRad = 0.0;
};

enum class Camera { Top, Bottom };

struct LinkMass {
  double massKg = 0.0;
  Eigen::Vector3d comM = Eigen::Vector3d::Zero();  // in the link's joint frame
  // The inertia tensor about the CoM in the link's frame (kg·m²), from nao_v6.yaml's
  // `inertia_kgm2`; none where the file has none (the physics body then estimates a box).
  std::optional<Eigen::Matrix3d> inertiaKgM2;
};

/// Arm links in chain order: shoulder (ShoulderPitch), biceps (ShoulderRoll), elbow (ElbowYaw),
/// forearm (ElbowRoll), hand (WristYaw).
inline constexpr std::size_t kArmLinkCount = 5;
/// Leg links in chain order: pelvis (HipYawPitch), hip (HipRoll), thigh (HipPitch),
/// tibia (KneePitch), ankle (AnklePitch), foot (AnkleRoll).
inline constexpr std::size_t kLegLinkCount = 6;

struct SoleOutline {
  double frontM = 0.0;  // from the sole frame origin (below the ankle-roll axis)
  double backM = 0.0;
  double innerM = 0.0;  // towards the other foot
  double outerM = 0.0;
  /// The outline's centre in the sole frame of that side (x forward, y left).
  Eigen::Vector2d centreInSoleM(Side s) const {
    return {(frontM - backM) / 2.0, sideSign(s) * (outerM - innerM) / 2.0};
  }
};

/// Where the four force sensors of a foot sit (nao_v6.yaml `fsr`): the LEFT foot's, in its sole
/// frame, in LoLA's order FrontLeft, FrontRight, RearLeft, RearRight. The right foot is the
/// mirror image (y → −y): its FrontLeft (inner) is the mirror of the left foot's FrontRight.
struct FsrLayout {
  std::array<Eigen::Vector2d, 4> leftFootXyM{};
  /// Sensor i (LoLA's order) of that side's foot in its sole frame.
  Eigen::Vector2d positionInSoleM(Side s, std::size_t i) const {
    if (s == Side::Left) return leftFootXyM[i];
    const Eigen::Vector2d& p = leftFootXyM[i ^ 1U];  // FL ↔ FR, RL ↔ RR
    return {p.x(), -p.y()};
  }
};

struct StandNumbers {
  double hipHeightM = 0.0;  // hip-joint centres above the ground
  double feetApartM = 0.0;  // between the two sole frame origins, along y of {R}
  double torsoPitchRad = 0.0;
  double comForwardM = 0.0;  // CoM ground point ahead of the centre of the feet
};

/// The foot's front as measured (nao_v6.yaml `foot_front`): the points, the degree of the fit,
/// and the contour fitted to them at load.
struct FootFront {
  std::vector<Eigen::Vector2d> pointsInRightSoleM;
  int degree = 0;
  FootContour contour;
};

struct RobotModel {
  double hipOffsetYM = 0.0;
  double hipOffsetZM = 0.0;
  double thighLengthM = 0.0;
  double tibiaLengthM = 0.0;
  double footHeightM = 0.0;
  double neckOffsetZM = 0.0;
  double shoulderOffsetYM = 0.0;
  double shoulderOffsetZM = 0.0;
  double upperArmLengthM = 0.0;
  double elbowOffsetYM = 0.0;
  double lowerArmLengthM = 0.0;
  double handOffsetXM = 0.0;
  double handOffsetZM = 0.0;
  CameraMount topCamera;
  CameraMount bottomCamera;
  /// Unit HipYawPitch axes in the torso frame at zero pose: [Left], [Right].
  std::array<Eigen::Vector3d, 2> hipYawPitchAxis{};

  LinkMass torso;
  LinkMass neck;
  LinkMass head;
  std::array<std::array<LinkMass, kArmLinkCount>, 2> arm{};  // [side][link], right mirrored
  std::array<std::array<LinkMass, kLegLinkCount>, 2> leg{};  // [side][link], right mirrored

  SoleOutline sole;
  FsrLayout fsr;
  Motors motors;
  StandNumbers stand;
  FootFront footFront;

  const Eigen::Vector3d& hipYawPitchAxisOf(Side s) const {
    return hipYawPitchAxis[s == Side::Left ? 0 : 1];
  }
  const CameraMount& camera(Camera c) const { return c == Camera::Top ? topCamera : bottomCamera; }
  /// Hip-joint centre in the torso frame, m.
  Eigen::Vector3d hipInTorsoM(Side s) const {
    return {0.0, sideSign(s) * hipOffsetYM, -hipOffsetZM};
  }
};

/// Sum of all link masses, kg. Real-time safe.
double totalMassKg(const RobotModel& model);

/// Loads nao_v6.yaml. Throws config::ConfigError naming the file and the key at fault
/// (missing, not a number, out of range, an axis the IK is not written for). Not real-time safe.
RobotModel loadRobotModel(const std::filesystem::path& file);
/// The same from nao_v6.yaml already read (and layered: config::ConfigDir::load).
RobotModel readRobotModel(const config::YamlNode& root);

}  // namespace naokick::model

#include "kinematics_commands.hpp"

#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "naokick/config/config_dir.hpp"
#include "naokick/model/center_of_mass.hpp"
#include "naokick/model/forward_kinematics.hpp"
#include "naokick/model/joint_limits.hpp"
#include "naokick/model/leg_ik.hpp"
#include "naokick/model/robot_model.hpp"
#include "naokick/model/rotation.hpp"
#include "naokick/tool/number_list.hpp"

namespace naokick::tool {
namespace {

namespace kin = model;

struct Options {
  std::string configDir = config::defaultConfigDir().string();
  bool json = false;
  std::string leg = "left";
  std::string joints;
  std::string sole;
  bool allowBeyondLimits = false;  // fk, com: compute for angles outside joints.yaml's limits
};

kin::Side sideOf(const std::string& leg) {
  return leg == "left" ? kin::Side::Left : kin::Side::Right;
}

nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

std::string text(const Eigen::Vector3d& v, int decimals) {
  return fmt::format("({:.{}f}, {:.{}f}, {:.{}f})", v.x(), decimals, v.y(), decimals, v.z(),
                     decimals);
}

void print(const Options& o, const nlohmann::json& j, const std::string& human) {
  if (o.json) {
    std::cout << j.dump() << "\n";
  } else {
    std::cout << human;
  }
}

kin::RobotModel robotModel(const Options& o) {
  return kin::loadRobotModel(std::filesystem::path(o.configDir) / "nao_v6.yaml");
}

model::JointLimits jointLimits(const Options& o) {
  return model::loadJointLimits(std::filesystem::path(o.configDir) / "joints.yaml");
}

/// --joints as one leg's or the whole body's angles; `what` says what they are in an error.
template <typename Angles>
Angles jointsOf(const Options& o, const char* what) {
  Angles q{};
  const std::vector<double> v = parseNumberList(o.joints, q.size(), what);
  std::copy(v.begin(), v.end(), q.begin());
  return q;
}

/// An angle beyond its joint's limits is refused (no real NAO can take it) unless
/// --allow-beyond-limits is given.
void checkLimit(const Options& o, const model::JointLimits& limits, lola::Joint joint, double q) {
  const model::JointLimit& l = limits[joint];
  if (o.allowBeyondLimits || l.contains(q)) return;
  throw UsageError(
      fmt::format("--joints: {} = {} rad is beyond its limits [{}, {}] (joints.yaml); "
                  "--allow-beyond-limits computes it anyway",
                  lola::name(joint), q, l.minRad, l.maxRad));
}

int runFk(const Options& o) {
  const kin::RobotModel model = robotModel(o);
  const auto leg = jointsOf<kin::LegAngles>(o, "--joints (hyp,hr,hp,kp,ap,ar in rad)");
  const model::JointLimits limits = jointLimits(o);
  for (std::size_t i = 0; i < leg.size(); ++i) {
    checkLimit(o, limits, kin::lolaJoint(sideOf(o.leg), static_cast<kin::LegJoint>(i)), leg[i]);
  }
  const Eigen::Isometry3d sole = kin::soleInTorso(model, sideOf(o.leg), leg);
  const Eigen::Vector3d rpy = kin::rpyFromRotation(sole.linear());
  print(o, {{"leg", o.leg}, {"position", vec(sole.translation())}, {"rpy", vec(rpy)}},
        fmt::format("{} sole in the torso frame:\n  position {} m\n  roll, pitch, yaw {} rad\n",
                    o.leg, text(sole.translation(), 5), text(rpy, 5)));
  return 0;
}

int runIk(const Options& o) {
  const kin::RobotModel model = robotModel(o);
  const model::JointLimits limits = jointLimits(o);
  const std::vector<double> v =
      parseNumberList(o.sole, 6, "--sole (x,y,z in m, roll,pitch,yaw in rad)");
  const Eigen::Isometry3d target = kin::poseFromXyzRpy({v[0], v[1], v[2]}, {v[3], v[4], v[5]});
  const kin::Side side = sideOf(o.leg);
  const kin::LegIkResult r = kin::solveLegIk(model, limits, side, target);
  const std::string why = kin::describe(r, side);
  nlohmann::json j = {{"leg", o.leg},
                      {"reachable", r.reachable()},
                      {"joints", r.anglesRad},
                      {"reason", kin::reasonName(r.reason)},
                      {"detail", why}};
  if (r.limitedJoint) j["limited_joint"] = lola::name(kin::lolaJoint(side, *r.limitedJoint));
  if (!r.reachable()) {
    j["position_error_m"] = r.positionErrorM;
    j["rotation_error_rad"] = r.rotationErrorRad;
  }
  const auto& a = r.anglesRad;
  print(o, j,
        fmt::format("{}\n  hyp {:.5f}  hr {:.5f}  hp {:.5f}  kp {:.5f}  ap {:.5f}  ar {:.5f} rad\n",
                    why, a[0], a[1], a[2], a[3], a[4], a[5]));
  return 0;
}

int runCom(const Options& o) {
  const kin::RobotModel model = robotModel(o);
  const auto q = jointsOf<kin::JointAngles>(o, "--joints (25 angles in LoLA order, rad)");
  const model::JointLimits limits = jointLimits(o);
  for (std::size_t i = 0; i < q.size(); ++i)
    checkLimit(o, limits, static_cast<lola::Joint>(i), q[i]);
  const Eigen::Vector3d torso = kin::comInTorso(model, q);
  const Eigen::Vector3d robot = kin::comInRobotFrame(model, q);
  const double mass = kin::totalMassKg(model);
  print(o, {{"com_torso", vec(torso)}, {"com_robot", vec(robot)}, {"total_mass_kg", mass}},
        fmt::format("centre of mass ({:.4f} kg):\n  torso frame {} m\n  {{R}} (ground between the "
                    "soles) {} m\n",
                    mass, text(torso, 5), text(robot, 5)));
  return 0;
}

}  // namespace

void addKinematicsCommands(CLI::App& app, std::function<int()>& run) {
  auto o = std::make_shared<Options>();
  auto common = [o](CLI::App* c) {
    c->add_flag("--json", o->json, "print one JSON object instead of text");
    c->add_option("--config", o->configDir, "folder with nao_v6.yaml and joints.yaml")
        ->capture_default_str();
  };
  const auto legOption = [o](CLI::App* c) {
    c->add_option("--leg", o->leg, "left or right")
        ->check(CLI::IsMember({"left", "right"}))
        ->capture_default_str();
  };

  CLI::App* fk =
      app.add_subcommand("fk", "the sole pose in the torso frame for one leg's joint angles");
  common(fk);
  legOption(fk);
  fk->add_option("--joints", o->joints, "hyp,hr,hp,kp,ap,ar (rad)")->required();
  fk->add_flag("--allow-beyond-limits", o->allowBeyondLimits,
               "compute for angles beyond joints.yaml's limits instead of refusing them");
  fk->callback([&run, o] { run = [o] { return runFk(*o); }; });

  CLI::App* ik =
      app.add_subcommand("ik", "leg joint angles for a sole pose in the torso frame (analytic IK)");
  common(ik);
  legOption(ik);
  ik->add_option("--sole", o->sole, "x,y,z (m),roll,pitch,yaw (rad) of the sole in the torso frame")
      ->required();
  ik->callback([&run, o] { run = [o] { return runIk(*o); }; });

  CLI::App* com =
      app.add_subcommand("com", "whole-body centre of mass in the torso frame and in {R}");
  common(com);
  com->add_option("--joints", o->joints, "25 comma-separated angles in LoLA order (rad)")
      ->required();
  com->add_flag("--allow-beyond-limits", o->allowBeyondLimits,
                "compute for angles beyond joints.yaml's limits instead of refusing them");
  com->callback([&run, o] { run = [o] { return runCom(*o); }; });
}

}  // namespace naokick::tool

#include "naokick/physics/physics_config.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "naokick/config/yaml_reader.hpp"
#include "naokick/fakelola/clock.hpp"
#include "naokick/fakelola/command_delay.hpp"

namespace naokick::physics {

int PhysicsConfig::stepsPerFrame() const {
  return static_cast<int>(std::lround(lola::kCycleS / timestepS));
}

double PhysicsConfig::ballRollingFrictionM() const {
  return ballRollingDecelerationMps2 * ballRadiusM * (1.0 + kBallInertiaRatio) / kGravityMps2;
}

double PhysicsConfig::footBallDampingRatio() const {
  if (footBallRestitution <= 0.0) return 1.0;
  const double l = std::log(footBallRestitution);
  return -l / std::sqrt(std::numbers::pi * std::numbers::pi + l * l);
}

namespace {

/// A point in the torso frame: three numbers, none more than 1 m out.
Eigen::Vector3d torsoPoint(const config::YamlNode& parent, const std::string& key) {
  const std::vector<double> v = parent.numbers(key, 3);
  for (const double x : v)
    if (std::abs(x) > 1.0) parent.child(key).fail("is more than 1 m from the torso");
  return {v[0], v[1], v[2]};
}

}  // namespace

PhysicsConfig loadPhysicsConfig(const std::filesystem::path& file) {
  const config::YamlNode root = config::YamlNode::load(file);
  PhysicsConfig c;
  const config::YamlNode sim = root.child("simulation");
  c.timestepS = sim.number("timestep_s", 0.0001, 0.006);
  const double delay =
      sim.number("command_delay_frames", 0, static_cast<double>(fakelola::kMaxCommandDelayFrames));
  if (delay != std::floor(delay)) sim.child("command_delay_frames").fail("must be a whole number");
  c.commandDelayFrames = static_cast<int>(delay);
  c.releaseStiffness = sim.number("release_stiffness", 0.0, 1.0);
  c.fallTiltDeg = sim.number("fall_tilt_deg", 5.0, 90.0);
  const double steps = lola::kCycleS / c.timestepS;
  if (std::abs(steps - std::round(steps)) > 1e-6)
    sim.child("timestep_s").fail("must divide the 12 ms frame into whole steps");

  const config::YamlNode servo = root.child("servo");
  c.positionGainPerStall = servo.number("position_gain_per_stall", 0.1, 1000.0);
  c.dampingS = servo.number("damping_s", 0.0, 1.0);
  c.jointDampingNms = servo.number("joint_damping_nms", 0.0, 10.0);

  // A contact's time constant: MuJoCo needs at least two physics steps to resolve it.
  const auto timeConstant = [&c](const config::YamlNode& node, const char* key) {
    const double t = node.number(key, 0.0005, 0.05);
    if (t < 2.0 * c.timestepS)
      node.child(key).fail(
          fmt::format("must be at least two physics steps ({} s)", 2.0 * c.timestepS));
    return t;
  };
  const config::YamlNode ground = root.child("ground");
  c.groundFriction = ground.number("friction", 0.05, 5.0);
  c.contactTimeConstS = timeConstant(ground, "sole_contact_time_constant_s");
  c.frictionImpedanceRatio = ground.number("friction_impedance_ratio", 1.0, 100.0);
  c.ballRollingDecelerationMps2 = ground.number("ball_rolling_deceleration_mps2", 0.0, 5.0);
  const config::YamlNode ball = root.child("ball");
  c.ballRadiusM = ball.number("radius_m", 0.01, 0.2);
  c.ballMassKg = ball.number("mass_kg", 0.001, 2.0);
  c.ballSlidingFriction = ball.number("sliding_friction", 0.0, 5.0);
  c.footBallContactTimeConstS = timeConstant(ball, "foot_contact_time_constant_s");
  // Below 0.01 the damping ratio is about 1.4 (no longer a bounce worth the name); 1 would be
  // an undamped contact.
  c.footBallRestitution = ball.number("foot_restitution", 0.0, 0.95);
  if (c.footBallRestitution > 0.0 && c.footBallRestitution < 0.01)
    ball.child("foot_restitution").fail("must be 0 (inelastic) or at least 0.01");
  c.footBallFriction = ball.number("foot_friction", 0.0, 5.0);

  const config::YamlNode imu = root.child("imu");
  c.accelerometerInTorsoM = torsoPoint(imu, "accelerometer_m");
  c.gyrometerInTorsoM = torsoPoint(imu, "gyrometer_m");
  c.gyroFrameMean = imu.boolean("gyro_frame_mean");
  return c;
}

}  // namespace naokick::physics

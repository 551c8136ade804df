// The body on its stand posture, commanded as naokick commands it: it must stand 60 s without
// falling, and its sensors must say what a standing NAO's say.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

#include "naokick/lola/decode.hpp"
#include "naokick/model/robot_model.hpp"
#include "naokick/physics/sim_scene.hpp"
#include "naokick/physics/sim_source.hpp"

namespace naokick::physics {
namespace {

const SimScene& scene() {
  static const SimScene s = loadSimScene(NAOKICK_CONFIG_DIR);
  return s;
}

lola::ActuatorFrame standCommand(float stiffness) {
  lola::ActuatorFrame a;
  for (std::size_t i = 0; i < lola::kJointCount; ++i) {
    a.position[i] = static_cast<float>(scene().stand.jointsRad[i]);
    a.stiffness[i] = stiffness;
  }
  return a;
}

constexpr std::uint16_t kPositionAndStiffness =
    lola::keyBit(lola::ActuatorKey::Position) | lola::keyBit(lola::ActuatorKey::Stiffness);

TEST(PhysicsStand, HeldUntilTheLegsAreStiffThenReleased) {
  SimSource sim(scene(), {0.5, 0.0}, fakelola::ChestPresses{});
  const double z0 = sim.body().torsoInWorld().translation().z();
  for (std::uint64_t f = 0; f < 50; ++f) (void)sim.nextFrame(f);  // stiffness 0: held
  EXPECT_FALSE(sim.outcome().released);
  EXPECT_DOUBLE_EQ(sim.body().torsoInWorld().translation().z(), z0) << "held still";
  sim.command(standCommand(1.0F), kPositionAndStiffness);
  // The reply to frame 49 first acts in frame 52, as on LoLA.
  for (std::uint64_t f = 50; f < 52; ++f) (void)sim.nextFrame(f);
  EXPECT_FALSE(sim.outcome().released) << "the command is 3 frames late";
  (void)sim.nextFrame(52);
  EXPECT_TRUE(sim.outcome().released);
}

TEST(PhysicsStand, StandsSixtySecondsWithoutFalling) {
  SimSource sim(scene(), {0.5, 0.0}, fakelola::ChestPresses{});
  sim.command(standCommand(1.0F), kPositionAndStiffness);
  const double z0 = sim.body().torsoInWorld().translation().z();
  lola::FrameDecoder decoder;
  lola::SensorFrame last;
  const std::uint64_t frames = 5000;  // 60 s
  for (std::uint64_t f = 0; f < frames; ++f) {
    const auto bytes = sim.nextFrame(f);
    ASSERT_EQ(bytes.size(), lola::kSensorFrameBytes);
    if (f + 1 == frames) {
      ASSERT_TRUE(decoder.decodeSensor(bytes, last).ok());
    }
  }
  const SimOutcome o = sim.outcome();
  EXPECT_TRUE(o.released);
  EXPECT_FALSE(o.fell);
  EXPECT_LT(o.maxTiltDeg, 3.0);
  // Commanded before frame 0 (as if in reply to frame −1): acts from frame 2.
  EXPECT_NEAR(o.simulatedS, static_cast<double>(frames - 2) * 0.012, 1e-6);
  // Still where it was put down, within the servos' sag.
  EXPECT_NEAR(sim.body().torsoInWorld().translation().z(), z0, 0.01);
  // The sensors of a standing NAO: gravity on −z, no turning, the weight on the FSRs.
  EXPECT_NEAR(last.accelerometer[2], -9.81F, 0.2F);
  EXPECT_NEAR(last.accelerometer[0], 0.0F, 0.5F);
  for (const float g : last.gyroscope) EXPECT_NEAR(g, 0.0F, 0.01F);
  const float load = std::accumulate(last.fsr.begin(), last.fsr.end(), 0.0F);
  const double mass = model::totalMassKg(scene().robot);
  EXPECT_NEAR(load, mass, 0.05 * mass);
  const float left = last.fsr[0] + last.fsr[1] + last.fsr[2] + last.fsr[3];
  EXPECT_NEAR(left, load / 2.0F, 0.15F * load) << "about half on each foot";
  for (std::size_t i = 0; i < lola::kJointCount; ++i)
    EXPECT_NEAR(last.position[i], scene().stand.jointsRad[i], 0.05)
        << lola::name(static_cast<lola::Joint>(i));
  // The ball 0.5 m ahead was not touched.
  EXPECT_FALSE(o.ball.kicked);
}

// The trace (--trace) as the kick's diagnosis reads it: standing, the right sole is 0.100 m to
// the right of the left one, flat and straight, both as commanded and in the body.
TEST(PhysicsStand, TraceHasTheKickingSoleAgainstTheSupportSole) {
  SimSource sim(scene(), {0.5, 0.0}, fakelola::ChestPresses{});
  sim.keepTrace(200);
  sim.command(standCommand(1.0F), kPositionAndStiffness);
  for (std::uint64_t f = 0; f < 200; ++f) (void)sim.nextFrame(f);
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("naokick-trace-" + std::to_string(::getpid()) + ".csv"))
                               .string();
  ASSERT_TRUE(sim.writeTrace(path));
  std::ifstream in(path);
  std::string header, row, line;
  std::getline(in, header);
  while (std::getline(in, line)) row = line;  // the last frame
  std::filesystem::remove(path);
  std::vector<std::string> names, values;
  for (std::stringstream h(header); std::getline(h, line, ',');) names.push_back(line);
  for (std::stringstream r(row); std::getline(r, line, ',');) values.push_back(line);
  ASSERT_EQ(names.size(), values.size());
  const auto column = [&](const std::string& name) {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) return std::stod(values[i]);
    ADD_FAILURE() << "no column " << name;
    return 0.0;
  };
  for (const char* who : {"plan", "sim"}) {
    const std::string p(who);
    EXPECT_NEAR(column(p + "_rsole_x"), 0.0, 0.002) << who;
    EXPECT_NEAR(column(p + "_rsole_y"), -0.100, 0.002) << who;
    EXPECT_NEAR(column(p + "_rsole_z"), 0.0, 0.002) << who;
    EXPECT_NEAR(column(p + "_rsole_yaw"), 0.0, 0.005) << who;
  }
  EXPECT_NEAR(column("lfoot_yaw"), 0.0, 0.005);
}

TEST(PhysicsStand, LimpBodyFalls) {
  // The test can fail: with too little stiffness the legs fold and the torso goes down.
  SimSource sim(scene(), {0.5, 0.0}, fakelola::ChestPresses{});
  lola::ActuatorFrame weak = standCommand(0.55F);  // released at 0.5 …
  sim.command(weak, kPositionAndStiffness);
  for (std::uint64_t f = 0; f < 10; ++f) (void)sim.nextFrame(f);
  sim.command(standCommand(0.0F), kPositionAndStiffness);  // … then let go
  for (std::uint64_t f = 10; f < 600; ++f) (void)sim.nextFrame(f);
  EXPECT_LT(sim.body().torsoInWorld().translation().z(), 0.2);
}

}  // namespace
}  // namespace naokick::physics

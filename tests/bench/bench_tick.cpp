// Compute time of the real-time path, piece by piece: decode one sensor frame, one tick of the
// module, encode one actuator frame, and all three together. The socket is not in here: the
// reply latency over a real socket is measured by scripts/bench-loop.

#include <benchmark/benchmark.h>

#include "naokick/lola/decode.hpp"
#include "naokick/lola/encode.hpp"
#include "naokick/motion/motion_module.hpp"

namespace {

using namespace naokick;

const model::Robot& robot() {
  static const model::Robot r = model::loadRobot(NAOKICK_CONFIG_DIR);
  return r;
}
const motion::MotionConfig& config() {
  static const motion::MotionConfig c = motion::loadMotionConfig(robot(), NAOKICK_CONFIG_DIR);
  return c;
}

lola::SensorFrame sitting() {
  lola::SensorFrame f;
  for (std::size_t i = 0; i < lola::kJointCount; ++i)
    f.position[i] = static_cast<float>(config().sit.postureRad[i]);
  f.robotConfig[0].assign("P0000073A03S83I00011");
  f.robotConfig[1].assign("6.0.0");
  f.robotConfig[2].assign("P0000074A03S84F00006");
  f.robotConfig[3].assign("6.0.0");
  f.accelerometer = {0.0F, 0.0F, -9.81F};
  f.temperature.fill(35.0F);
  f.battery.charge = 0.99F;  // an empty battery would refuse the stand-up (docs/safety.md)
  return f;
}

void BM_DecodeSensorFrame(benchmark::State& state) {
  lola::FrameBuffer bytes;
  lola::encodeSensor(sitting(), bytes);
  lola::FrameDecoder decoder;
  lola::SensorFrame out;
  for (auto _ : state) {
    auto r = decoder.decodeSensor(bytes.bytes(), out);
    benchmark::DoNotOptimize(r);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes.size()));
}
BENCHMARK(BM_DecodeSensorFrame);

void BM_EncodeActuatorFrame(benchmark::State& state) {
  lola::ActuatorFrame cmd;
  lola::FrameBuffer out;
  for (auto _ : state) {
    benchmark::DoNotOptimize(lola::encodeActuator(cmd, out));
  }
}
BENCHMARK(BM_EncodeActuatorFrame);

/// One tick while standing up (the busiest motion there is so far), restarted as needed.
void BM_TickStandingUp(benchmark::State& state) {
  motion::MotionModule module(robot(), config());
  lola::SensorFrame f = sitting();
  for (auto _ : state) {
    const auto& cmd = module.tick(f, {.stand = true, .stop = false});
    benchmark::DoNotOptimize(cmd);
    if (module.state() == motion::State::Standing) {
      state.PauseTiming();
      module.onReconnect();  // restarts the stand-up from the measured (sitting) pose
      state.ResumeTiming();
    }
  }
}
BENCHMARK(BM_TickStandingUp);

void BM_DecodeTickEncode(benchmark::State& state) {
  lola::FrameBuffer in;
  lola::encodeSensor(sitting(), in);
  lola::FrameDecoder decoder;
  lola::SensorFrame f;
  lola::FrameBuffer out;
  motion::MotionModule module(robot(), config());
  for (auto _ : state) {
    decoder.decodeSensor(in.bytes(), f);
    const auto& cmd = module.tick(f, {.stand = true, .stop = false});
    lola::encodeActuator(cmd, out);
    benchmark::DoNotOptimize(out);
    if (module.state() == motion::State::Standing) {
      state.PauseTiming();
      module.onReconnect();
      state.ResumeTiming();
    }
  }
}
BENCHMARK(BM_DecodeTickEncode);

}  // namespace

BENCHMARK_MAIN();

// Fuzz target: motion.yaml as motion::loadMotionConfig reads it (over the real robot body from
// the build's config/), through config::ConfigDir. Only config::ConfigError may come out.

#include <cstddef>
#include <cstdint>

#include "config_fuzz.hpp"
#include "naokick/config/config_dir.hpp"
#include "naokick/model/robot.hpp"
#include "naokick/motion/motion_config.hpp"

using namespace naokick;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const model::Robot robot = model::loadRobot(config::defaultConfigDir());
  static const fuzz::ScratchConfig scratch("motion.yaml");
  scratch.write(data, size);
  fuzz::expectOnlyConfigError(
      [&] { (void)motion::loadMotionConfig(robot, config::ConfigDir(scratch.dir())); });
  return 0;
}

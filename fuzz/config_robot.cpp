// Fuzz target: nao_v6.yaml as model::loadRobot reads it (with the build's joints.yaml beside
// it), through config::ConfigDir. Only config::ConfigError may come out.

#include <cstddef>
#include <cstdint>
#include <filesystem>

#include "config_fuzz.hpp"
#include "naokick/config/config_dir.hpp"
#include "naokick/model/robot.hpp"

using namespace naokick;

namespace {

const fuzz::ScratchConfig& scratchWithJoints() {
  static const fuzz::ScratchConfig scratch("nao_v6.yaml");
  std::filesystem::copy_file(config::defaultConfigDir() / "joints.yaml",
                             scratch.dir() / "joints.yaml",
                             std::filesystem::copy_options::overwrite_existing);
  return scratch;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const fuzz::ScratchConfig& scratch = scratchWithJoints();
  scratch.write(data, size);
  fuzz::expectOnlyConfigError([&] { (void)model::loadRobot(config::ConfigDir(scratch.dir())); });
  return 0;
}

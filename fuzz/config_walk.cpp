// Fuzz target: walk.yaml as walk::readWalkConfig reads it. Only config::ConfigError may come
// out.

#include <cstddef>
#include <cstdint>

#include "config_fuzz.hpp"
#include "naokick/config/yaml_reader.hpp"
#include "naokick/walk/walk_config.hpp"

using namespace naokick;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const fuzz::ScratchConfig scratch("walk.yaml");
  const auto& file = scratch.write(data, size);
  fuzz::expectOnlyConfigError([&] { (void)walk::readWalkConfig(config::YamlNode::load(file)); });
  return 0;
}

#pragma once
// The project's real kick config, loaded as the module loads it (beside motion_fixture.hpp's
// motion config).

#include <filesystem>

#include "naokick/kick/kick_config.hpp"

namespace naokick::test {

inline const kick::KickConfig& kickConfig() {
  static const kick::KickConfig c =
      kick::loadKickConfig(std::filesystem::path(NAOKICK_CONFIG_DIR) / "kick.yaml");
  return c;
}

}  // namespace naokick::test

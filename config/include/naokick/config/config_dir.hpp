#pragma once
// Where the config files are, and which of them are in effect for this robot: the defaults
// (config/) and, layered over them, sparse per-robot override folders chosen by the ids LoLA
// reports (RobotConfig): config/robots/body/<BodyId>/ then config/robots/head/<HeadId>/, as
// B-Human's Config/Robots/<name>/ and HULKs' body.<id>/head.<id> parameters are. A missing
// override folder is fine; a broken one (a file or key the defaults do not have, a value of the
// wrong kind, not YAML) is named with its file and key.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "naokick/config/yaml_reader.hpp"

namespace naokick::config {

class ConfigDir {
 public:
  /// The defaults only. Implicit: a folder is a ConfigDir with no overrides.
  ConfigDir(std::filesystem::path defaults);  // NOLINT(google-explicit-constructor)
  ConfigDir(const char* defaults) : ConfigDir(std::filesystem::path(defaults)) {}         // NOLINT
  ConfigDir(const std::string& defaults) : ConfigDir(std::filesystem::path(defaults)) {}  // NOLINT
  ConfigDir(std::filesystem::path defaults, std::vector<std::filesystem::path> overrides);

  /// The YAML file `name` (e.g. "camera.yaml") of the defaults with the same file of every
  /// override folder, where it has one, merged over it: maps key by key, anything else
  /// replaced whole. Throws ConfigError naming the file and key at fault. Not real-time safe.
  YamlNode load(std::string_view name) const;
  /// A file that is replaced whole, not merged (a DMS network's weights, `dms/bottom.yaml`):
  /// the last override folder's if it has one, else the default's.
  std::filesystem::path resolve(const std::filesystem::path& name) const;

  const std::filesystem::path& defaults() const { return defaults_; }
  const std::vector<std::filesystem::path>& overrides() const { return overrides_; }

 private:
  std::filesystem::path defaults_;
  std::vector<std::filesystem::path> overrides_;
};

/// The robot LoLA reports, by its ids; an empty id has no folder.
struct RobotIds {
  std::string bodyId;
  std::string headId;
};

/// The defaults in `defaults` with the override folders of robot `ids` that exist. Every file of
/// those folders is read once and checked against the defaults here, so a broken override stops
/// start-up before any stiffness is set. Throws ConfigError naming the file (and key). An id
/// that is not a plain name (letters, digits, '-', '_', '.'; not "." or "..") is refused too.
ConfigDir configForRobot(const std::filesystem::path& defaults, const RobotIds& ids);

/// Where the config files are by default: $NAOKICK_CONFIG_DIR when set and not empty (the
/// bundle's launcher sets it), else <directory of the running executable>/../config.
std::filesystem::path defaultConfigDir();

}  // namespace naokick::config

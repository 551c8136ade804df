#include "naokick/config/config_dir.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <system_error>

namespace naokick::config {
namespace {

bool plainName(std::string_view id) {
  if (id.empty() || id == "." || id == "..") return false;
  return std::all_of(id.begin(), id.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
           c == '_' || c == '.';
  });
}

/// Every file of an override folder must have a default to override, and merge over it.
void checkOverrideFolder(const std::filesystem::path& defaults, const std::filesystem::path& folder,
                         const ConfigDir& layered) {
  for (const auto& entry : std::filesystem::recursive_directory_iterator(folder)) {
    if (!entry.is_regular_file()) continue;
    const std::filesystem::path name = std::filesystem::relative(entry.path(), folder);
    if (!std::filesystem::exists(defaults / name)) {
      throw ConfigError(fmt::format("{}: overrides nothing: the defaults have no {}",
                                    entry.path().string(), (defaults / name).string()));
    }
    if (entry.path().extension() != ".yaml") continue;
    if (name.parent_path().empty()) {
      (void)layered.load(name.string());  // merged: keys and kinds checked
    } else {
      (void)YamlNode::load(entry.path());  // replaced whole (weights): YAML at least
    }
  }
}

}  // namespace

ConfigDir::ConfigDir(std::filesystem::path defaults) : defaults_(std::move(defaults)) {}

ConfigDir::ConfigDir(std::filesystem::path defaults, std::vector<std::filesystem::path> overrides)
    : defaults_(std::move(defaults)), overrides_(std::move(overrides)) {}

YamlNode ConfigDir::load(std::string_view name) const {
  std::vector<std::filesystem::path> layers{defaults_ / name};
  for (const auto& folder : overrides_) {
    if (std::filesystem::exists(folder / name)) layers.push_back(folder / name);
  }
  return YamlNode::loadLayered(layers);
}

std::filesystem::path ConfigDir::resolve(const std::filesystem::path& name) const {
  for (auto it = overrides_.rbegin(); it != overrides_.rend(); ++it) {
    if (std::filesystem::exists(*it / name)) return *it / name;
  }
  return defaults_ / name;
}

ConfigDir configForRobot(const std::filesystem::path& defaults, const RobotIds& ids) {
  std::vector<std::filesystem::path> folders;
  for (const auto& [kind, id] : {std::pair{"body", ids.bodyId}, std::pair{"head", ids.headId}}) {
    if (id.empty()) continue;
    if (!plainName(id)) {
      throw ConfigError(
          fmt::format("the robot's {} id '{}' is not a plain name: no override "
                      "folder can be chosen by it",
                      kind, id));
    }
    const std::filesystem::path folder = defaults / "robots" / kind / id;
    if (std::filesystem::is_directory(folder)) folders.push_back(folder);
  }
  ConfigDir layered(defaults, folders);
  for (const auto& folder : folders) checkOverrideFolder(defaults, folder, layered);
  return layered;
}

std::filesystem::path defaultConfigDir() {
  // The bundle's launcher sets it: there /proc/self/exe is the bundled loader, not the program.
  if (const char* dir = std::getenv("NAOKICK_CONFIG_DIR"); dir != nullptr && *dir != '\0') {
    return dir;
  }
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return "config";
  return exe.parent_path().parent_path() / "config";
}

}  // namespace naokick::config

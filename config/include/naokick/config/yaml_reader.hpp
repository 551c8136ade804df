#pragma once
// Small helpers for reading YAML config with errors that name the file and the key path.

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "naokick/config/config_error.hpp"
#include "naokick/lola/joints.hpp"

namespace naokick::config {

/// A YAML node together with the file it came from and its key path, for error messages.
class YamlNode {
 public:
  /// Loads a file; throws ConfigError if it is missing or not YAML.
  static YamlNode load(const std::filesystem::path& file);
  /// Loads layers[0] and merges each later file over it: maps key by key, a scalar or a list
  /// replaced whole. A later file may only set keys the first has, with a value of the same
  /// kind; otherwise ConfigError names that file and key. A value from a later file names that
  /// file in its errors.
  static YamlNode loadLayered(const std::vector<std::filesystem::path>& layers);

  YamlNode child(const std::string& key) const;  // throws if missing
  bool has(const std::string& key) const;
  double number(const std::string& key) const;  // throws if missing or not a number
  /// A number that must satisfy lo ≤ v ≤ hi.
  double number(const std::string& key, double lo, double hi) const;
  /// A list of exactly `count` finite numbers, e.g. `com_m: [0.01, 0, -0.02]`; throws naming
  /// the element that is not a number or not finite.
  std::vector<double> numbers(const std::string& key, std::size_t count) const;
  /// `true` or `false` (YAML's spellings); throws if missing or anything else.
  bool boolean(const std::string& key) const;
  /// A map that names all 25 joints; throws on a missing or unknown joint name.
  lola::JointArray<double> jointMap(const std::string& key) const;
  /// A key that has moved elsewhere must not be left behind unread: throws, saying where to.
  void refuseMoved(const std::string& key, const std::string& nowAt) const;
  [[noreturn]] void fail(const std::string& what) const;
  const std::string& path() const { return path_; }
  const YAML::Node& node() const { return node_; }

 private:
  /// Key path → the override file its value came from.
  using Origins = std::map<std::string, std::string>;
  YamlNode(YAML::Node node, std::string file, std::string path,
           std::shared_ptr<const Origins> origins = nullptr)
      : node_(std::move(node)),
        file_(std::move(file)),
        path_(std::move(path)),
        origins_(std::move(origins)) {}
  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::shared_ptr<const Origins> origins_;
};

}  // namespace naokick::config

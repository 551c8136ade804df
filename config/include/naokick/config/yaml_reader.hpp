#pragma once
// Small helpers for reading YAML config with errors that name the file and the key path.
// Configs are strict: a file with a duplicate key or a key that is not a plain name is refused
// when loaded; a loader that has read a whole file calls refuseUnread() so that a key nobody
// reads (a typo, a stale key) is refused too. A new key only has to be read to be accepted.

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "naokick/config/config_error.hpp"
#include "naokick/lola/joints.hpp"

namespace naokick::config {

/// A YAML node together with the file it came from and its key path, for error messages.
class YamlNode {
 public:
  /// Loads a file; throws ConfigError if it is missing, a directory, not YAML, or has a map with
  /// a key twice (both lines named) or a key that is not a plain name.
  static YamlNode load(const std::filesystem::path& file);
  /// Loads layers[0] and merges each later file over it: maps key by key, a scalar or a list
  /// replaced whole. A later file may only set keys the first has, with a value of the same
  /// kind; otherwise ConfigError names that file and key. A value from a later file names that
  /// file in its errors.
  static YamlNode loadLayered(const std::vector<std::filesystem::path>& layers);

  /// Throws if missing, suggesting a key of this map spelled alike ("did you mean").
  YamlNode child(const std::string& key) const;
  bool has(const std::string& key) const;
  double number(const std::string& key) const;  // throws if missing or not a number
  /// A number that must satisfy lo ≤ v ≤ hi.
  double number(const std::string& key, double lo, double hi) const;
  /// A number that must satisfy 0 < v ≤ hi (a mass, a length).
  double positive(const std::string& key, double hi) const;
  /// A whole number lo ≤ v ≤ hi: `1.5` is refused, not truncated.
  int integer(const std::string& key, int lo, int hi) const;
  /// A list of exactly `count` finite numbers, e.g. `com_m: [0.01, 0, -0.02]`; throws naming
  /// the element that is not a number or not finite.
  std::vector<double> numbers(const std::string& key, std::size_t count) const;
  /// `true` or `false` (YAML's spellings); throws if missing or anything else.
  bool boolean(const std::string& key) const;
  /// A map that names all 25 joints; throws on a missing or unknown joint name.
  lola::JointArray<double> jointMap(const std::string& key) const;
  /// The keys of this map, in file order; throws if this is not a map.
  std::vector<std::string> keys() const;
  /// Every key under this node must have been read (child, number, ... or node()): throws
  /// naming the file and the first key that was not. Call it on a file's top once every reader
  /// of that file has run.
  void refuseUnread() const;
  /// A key that has moved elsewhere must not be left behind unread: throws, saying where to.
  void refuseMoved(const std::string& key, const std::string& nowAt) const;
  [[noreturn]] void fail(const std::string& what) const;
  const std::string& path() const { return path_; }
  /// The raw node, for a reader that checks its contents itself: counts as all read.
  const YAML::Node& node() const;

 private:
  /// Key path → the override file its value came from.
  using Origins = std::map<std::string, std::string>;
  /// Which key paths of one loaded file have been read, shared by all its nodes.
  struct ReadLog {
    std::set<std::string> read;   // child() was called on it
    std::set<std::string> whole;  // node() was called on it: its contents are the reader's
  };
  YamlNode(YAML::Node node, std::string file, std::string path,
           std::shared_ptr<const Origins> origins = nullptr,
           std::shared_ptr<ReadLog> reads = std::make_shared<ReadLog>())
      : node_(std::move(node)),
        file_(std::move(file)),
        path_(std::move(path)),
        origins_(std::move(origins)),
        reads_(std::move(reads)) {}
  std::string keyPath(const std::string& key) const;
  std::string fileOf(const std::string& keyPath) const;
  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::shared_ptr<const Origins> origins_;
  std::shared_ptr<ReadLog> reads_;
};

}  // namespace naokick::config

#pragma once
// The strictness checks of YamlNode that walk a whole file: duplicate keys, keys that are not
// names, and the spelling suggestion for a key that is missing or unknown.

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace naokick::config::detail {

/// Throws ConfigError if a map anywhere in `root` has a key twice (yaml-cpp would silently keep
/// one of them) or a key that is not a scalar; names `file`, the key path and the lines.
void refuseDuplicateKeys(const YAML::Node& root, const std::string& file);

/// The candidate spelled most like `key` (at most 2 edits, and fewer than half its length), or
/// "" if none is.
std::string closestKey(const std::string& key, const std::vector<std::string>& candidates);

/// ", did you mean 'x'?" for the closest candidate, or "".
std::string didYouMean(const std::string& key, const std::vector<std::string>& candidates);

}  // namespace naokick::config::detail

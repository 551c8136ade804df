#include "yaml_checks.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "naokick/config/config_error.hpp"
#include "naokick/config/yaml_reader.hpp"

namespace naokick::config {
namespace detail {
namespace {

std::string lineOf(const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  return m.is_null() ? std::string("?") : std::to_string(m.line + 1);
}

std::string join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

void walk(const YAML::Node& n, const std::string& path, const std::string& file) {
  if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) walk(n[i], fmt::format("{}[{}]", path, i), file);
    return;
  }
  if (!n.IsMap()) return;
  std::map<std::string, std::string> firstLine;
  for (const auto& kv : n) {
    if (!kv.first.IsScalar()) {
      throw ConfigError(fmt::format("{}: {}: line {}: a key that is not a name (a {})", file,
                                    path.empty() ? "(top)" : path, lineOf(kv.first),
                                    kv.first.IsSequence() ? "list" : "map or nothing"));
    }
    const auto key = kv.first.Scalar();
    const auto [it, inserted] = firstLine.emplace(key, lineOf(kv.first));
    if (!inserted) {
      throw ConfigError(fmt::format("{}: {}: is given twice (lines {} and {})", file,
                                    join(path, key), it->second, lineOf(kv.first)));
    }
    walk(kv.second, join(path, key), file);
  }
}

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

}  // namespace

void refuseDuplicateKeys(const YAML::Node& root, const std::string& file) { walk(root, "", file); }

std::string closestKey(const std::string& key, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t bestDistance = std::min<std::size_t>(3, (key.size() + 1) / 2);
  for (const auto& c : candidates) {
    const std::size_t d = editDistance(key, c);
    if (c != key && d < bestDistance) {
      best = c;
      bestDistance = d;
    }
  }
  return best;
}

std::string didYouMean(const std::string& key, const std::vector<std::string>& candidates) {
  const std::string best = closestKey(key, candidates);
  return best.empty() ? std::string() : fmt::format(", did you mean '{}'?", best);
}

}  // namespace detail

void YamlNode::refuseUnread() const {
  if (!node_.IsMap() || reads_->whole.count(path_) != 0) return;
  std::vector<std::string> read;
  for (const auto& kv : node_) {
    if (reads_->read.count(keyPath(kv.first.Scalar())) != 0) read.push_back(kv.first.Scalar());
  }
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    const std::string p = keyPath(key);
    if (reads_->read.count(p) == 0) {
      throw ConfigError(fmt::format("{}: {}: unknown key: nothing reads it{}", fileOf(p), p,
                                    detail::didYouMean(key, read)));
    }
    YamlNode(kv.second, fileOf(p), p, origins_, reads_).refuseUnread();
  }
}

}  // namespace naokick::config

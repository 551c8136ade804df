#include "naokick/config/yaml_reader.hpp"

#include <fmt/format.h>

#include <cmath>

#include "yaml_checks.hpp"

namespace naokick::config {

namespace {

YAML::Node loadFile(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) {
    throw ConfigError(fmt::format("{}: config file not found", file.string()));
  }
  if (std::filesystem::is_directory(file)) {
    throw ConfigError(fmt::format("{}: is a directory, not a config file", file.string()));
  }
  try {
    YAML::Node root = YAML::LoadFile(file.string());
    detail::refuseDuplicateKeys(root, file.string());
    return root;
  } catch (const YAML::Exception& e) {
    throw ConfigError(fmt::format("{}: not valid YAML: {}", file.string(), e.what()));
  }
}

const char* kindName(const YAML::Node& n) {
  if (n.IsMap()) return "a map";
  if (n.IsSequence()) return "a list";
  if (n.IsScalar()) return "a value";
  return "empty";
}

/// Merges `over` (from `file`) into `base` at key path `path`, recording where values came from.
void mergeOver(YAML::Node base, const YAML::Node& over, const std::string& path,
               const std::string& file, const std::string& defaults,
               std::map<std::string, std::string>& origins) {
  if (!over.IsMap()) {
    throw ConfigError(fmt::format("{}: {}: is {}, not a map of keys to override", file,
                                  path.empty() ? "(top)" : path, kindName(over)));
  }
  for (const auto& kv : over) {
    const auto key = kv.first.Scalar();  // a name: refuseDuplicateKeys checked it
    const std::string p = path.empty() ? key : path + "." + key;
    YAML::Node target = base[key];
    if (!base.IsMap() || !target) {
      throw ConfigError(
          fmt::format("{}: {}: overrides nothing: {} has no such key", file, p, defaults));
    }
    if (kv.second.IsMap() && target.IsMap()) {
      mergeOver(target, kv.second, p, file, defaults, origins);
      continue;
    }
    if (kindName(kv.second) != kindName(target)) {
      throw ConfigError(fmt::format("{}: {}: is {} where {} has {}", file, p, kindName(kv.second),
                                    defaults, kindName(target)));
    }
    base[key] = YAML::Clone(kv.second);
    origins[p] = file;
  }
}

}  // namespace

YamlNode YamlNode::load(const std::filesystem::path& file) {
  return YamlNode(loadFile(file), file.string(), "");
}

YamlNode YamlNode::loadLayered(const std::vector<std::filesystem::path>& layers) {
  if (layers.empty()) throw ConfigError("no config file to load");
  if (layers.size() == 1) return load(layers.front());
  YAML::Node merged = loadFile(layers.front());
  auto origins = std::make_shared<Origins>();
  for (std::size_t i = 1; i < layers.size(); ++i) {
    mergeOver(merged, loadFile(layers[i]), "", layers[i].string(), layers.front().string(),
              *origins);
  }
  return YamlNode(merged, layers.front().string(), "", std::move(origins));
}

void YamlNode::fail(const std::string& what) const {
  throw ConfigError(fmt::format("{}: {}: {}", file_, path_.empty() ? "(top)" : path_, what));
}

void YamlNode::refuseMoved(const std::string& key, const std::string& nowAt) const {
  if (has(key)) child(key).fail("has moved to " + nowAt);
}

bool YamlNode::has(const std::string& key) const { return node_.IsMap() && node_[key]; }

std::string YamlNode::keyPath(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

std::string YamlNode::fileOf(const std::string& keyPath) const {
  if (origins_) {
    if (const auto it = origins_->find(keyPath); it != origins_->end()) return it->second;
  }
  return file_;
}

const YAML::Node& YamlNode::node() const {
  reads_->whole.insert(path_);
  return node_;
}

std::vector<std::string> YamlNode::keys() const {
  if (!node_.IsMap()) fail(fmt::format("is {}, not a map", kindName(node_)));
  std::vector<std::string> out;
  for (const auto& kv : node_) out.push_back(kv.first.Scalar());
  return out;
}

YamlNode YamlNode::child(const std::string& key) const {
  const std::string p = keyPath(key);
  if (!node_.IsMap())
    fail(fmt::format("is {}, not a map (looking for '{}')", kindName(node_), key));
  const YAML::Node c = node_[key];
  if (!c)
    throw ConfigError(fmt::format("{}: {}: missing{}", file_, p, detail::didYouMean(key, keys())));
  reads_->read.insert(p);
  return YamlNode(c, fileOf(p), p, origins_, reads_);
}

double YamlNode::number(const std::string& key) const {
  const YamlNode c = child(key);
  double v = 0.0;
  try {
    if (!c.node_.IsScalar()) c.fail("is not a number");
    v = c.node_.as<double>();
  } catch (const YAML::Exception&) {
    c.fail(fmt::format("'{}' is not a number", c.node_.as<std::string>("?")));
  }
  if (!std::isfinite(v)) c.fail("is not finite");
  return v;
}

double YamlNode::number(const std::string& key, double lo, double hi) const {
  const double v = number(key);
  if (v < lo || v > hi) child(key).fail(fmt::format("{} is outside [{}, {}]", v, lo, hi));
  return v;
}

double YamlNode::positive(const std::string& key, double hi) const {
  const double v = number(key);
  if (!(v > 0.0) || v > hi)
    child(key).fail(fmt::format("{} is not in (0, {}]: must be above 0", v, hi));
  return v;
}

int YamlNode::integer(const std::string& key, int lo, int hi) const {
  const double v = number(key);
  if (v != std::round(v)) child(key).fail(fmt::format("{} is not a whole number", v));
  if (v < lo || v > hi) child(key).fail(fmt::format("{} is outside [{}, {}]", v, lo, hi));
  return static_cast<int>(v);
}

std::vector<double> YamlNode::numbers(const std::string& key, std::size_t count) const {
  const YamlNode c = child(key);
  if (!c.node_.IsSequence() || c.node_.size() != count)
    c.fail(fmt::format("is not a list of {} numbers", count));
  std::vector<double> v(count);
  for (std::size_t i = 0; i < count; ++i) {
    try {
      v[i] = c.node_[i].as<double>();
    } catch (const YAML::Exception&) {
      c.fail(fmt::format("element {} is not a number", i));
    }
    if (!std::isfinite(v[i])) c.fail(fmt::format("element {} is not finite", i));
  }
  return v;
}

bool YamlNode::boolean(const std::string& key) const {
  const YamlNode c = child(key);
  try {
    if (c.node_.IsScalar()) return c.node_.as<bool>();
  } catch (const YAML::Exception&) {
  }
  c.fail(fmt::format("'{}' is not true or false", c.node_.as<std::string>("?")));
}

lola::JointArray<double> YamlNode::jointMap(const std::string& key) const {
  const YamlNode m = child(key);
  if (!m.node_.IsMap()) m.fail("is not a map of joint names");
  for (const auto& name : m.keys()) {
    if (!lola::jointFromName(name)) m.fail(fmt::format("unknown joint '{}'", name));
  }
  lola::JointArray<double> out;
  for (std::size_t i = 0; i < lola::kJointCount; ++i) {
    out[i] = m.number(std::string(lola::kJointNames[i]));
  }
  return out;
}

}  // namespace naokick::config

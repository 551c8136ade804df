#include "naokick/config/yaml_reader.hpp"

#include <fmt/format.h>

#include <cmath>

namespace naokick::config {

YamlNode YamlNode::load(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) {
    throw ConfigError(fmt::format("{}: config file not found", file.string()));
  }
  try {
    return YamlNode(YAML::LoadFile(file.string()), file.string(), "");
  } catch (const YAML::Exception& e) {
    throw ConfigError(fmt::format("{}: not valid YAML: {}", file.string(), e.what()));
  }
}

void YamlNode::fail(const std::string& what) const {
  throw ConfigError(fmt::format("{}: {}: {}", file_, path_.empty() ? "(top)" : path_, what));
}

bool YamlNode::has(const std::string& key) const { return node_.IsMap() && node_[key]; }

YamlNode YamlNode::child(const std::string& key) const {
  const std::string p = path_.empty() ? key : path_ + "." + key;
  if (!node_.IsMap()) fail("is not a map");
  const YAML::Node c = node_[key];
  if (!c) throw ConfigError(fmt::format("{}: {}: missing", file_, p));
  return YamlNode(c, file_, p);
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
  for (const auto& kv : m.node_) {
    const auto name = kv.first.as<std::string>();
    if (!lola::jointFromName(name)) m.fail(fmt::format("unknown joint '{}'", name));
  }
  lola::JointArray<double> out;
  for (std::size_t i = 0; i < lola::kJointCount; ++i) {
    out[i] = m.number(std::string(lola::kJointNames[i]));
  }
  return out;
}

}  // namespace naokick::config

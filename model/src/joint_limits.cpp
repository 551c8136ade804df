#include "naokick/model/joint_limits.hpp"

#include <fmt/format.h>

#include "naokick/config/yaml_reader.hpp"

namespace naokick::model {

using config::YamlNode;

JointLimits loadJointLimits(const std::filesystem::path& file) {
  const YamlNode root = YamlNode::load(file);
  JointLimits limits = readJointLimits(root);
  root.refuseUnread();
  return limits;
}

JointLimits readJointLimits(const YamlNode& root) {
  const YamlNode joints = root.child("joints");
  for (const auto& name : joints.keys()) {
    if (!lola::jointFromName(name)) joints.fail(fmt::format("unknown joint '{}'", name));
  }
  JointLimits limits;
  for (std::size_t i = 0; i < lola::kJointCount; ++i) {
    const YamlNode j = joints.child(std::string(lola::kJointNames[i]));
    JointLimit& l = limits[i];
    l.minRad = j.number("min_rad", -3.2, 3.2);
    l.maxRad = j.number("max_rad", -3.2, 3.2);
    l.speedRadPerS = j.number("speed_radps", 0.01, 100.0);
    if (l.minRad >= l.maxRad)
      j.fail(fmt::format("min_rad {} is not below max_rad {}", l.minRad, l.maxRad));
  }
  return limits;
}

}  // namespace naokick::model

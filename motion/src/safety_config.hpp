#pragma once
// motion.yaml's safety sections beyond `safety` itself: plausibility, deadline, robot_limits,
// fall. Each reads every key it knows and checks its range. Not real-time safe.

#include "naokick/config/yaml_reader.hpp"
#include "naokick/motion/motion_config.hpp"

namespace naokick::motion {

PlausibilityConfig loadPlausibility(const config::YamlNode& node);
DeadlineConfig loadDeadline(const config::YamlNode& node);
RobotLimitsConfig loadRobotLimits(const config::YamlNode& node);
FallConfig loadFall(const config::YamlNode& node, const model::JointLimits& limits);

}  // namespace naokick::motion

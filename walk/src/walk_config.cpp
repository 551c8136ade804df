#include "naokick/walk/walk_config.hpp"

namespace naokick::walk {

using config::YamlNode;

WalkConfig loadWalkConfig(const std::filesystem::path& file) {
  return readWalkConfig(YamlNode::load(file));
}

WalkConfig readWalkConfig(const YamlNode& root) {
  WalkConfig c;
  const YamlNode gait = root.child("gait");
  c.stepS = gait.number("step_s", 0.1, 1.0);
  c.doubleSupportS = gait.number("double_support_s", 0.0, 0.5 * c.stepS);
  c.stepHeightM = gait.number("step_height_m", 0.0, 0.05);
  c.startS = gait.number("start_s", 0.1, 3.0);
  c.endS = gait.number("end_s", 0.1, 3.0);
  c.settleS = gait.number("settle_s", 0.0, 3.0);
  c.stanceBalance = gait.boolean("stance_balance");

  const YamlNode preview = root.child("zmp_preview");
  c.previewHorizonS = preview.number("horizon_s", 0.2, 3.0);
  c.trackingWeight = preview.number("tracking_weight", 1e-6, 1e6);
  c.jerkWeight = preview.number("jerk_weight", 1e-12, 1.0);

  const YamlNode limits = root.child("limits");
  c.forwardMps = limits.number("forward_mps", 0.0, 0.5);
  c.backwardMps = limits.number("backward_mps", 0.0, 0.5);
  c.sidewaysMps = limits.number("sideways_mps", 0.0, 0.5);
  c.turnRadPerS = limits.number("turn_rad_per_s", 0.0, 2.0);
  c.accelerationMps2 = limits.number("acceleration_mps2", 0.01, 2.0);
  c.turnAccelerationRadPerS2 = limits.number("turn_acceleration_rad_per_s2", 0.01, 10.0);
  c.longestWalkS = limits.number("longest_walk_s", 0.5, 13.0);
  root.refuseUnread();
  return c;
}

}  // namespace naokick::walk

#pragma once
// naokick-tool experiment --sweep: the paper's settings of §IV.B, the same cases as
// tests/unit/test_kick_experiments.cpp. table2: Table II's kick; target-y: the ball at
// (0.15, −0.05) toward (1.7, p_Ty), p_Ty = −0.05 … 0.55 (Fig. 12); ball-grid: toward
// (1.7, 0.55) with the ball on a 3 × 3 grid (Fig. 13).

#include <Eigen/Core>
#include <string>
#include <vector>

namespace naokick::tool {

struct ExperimentSetting {
  std::string name;   // folder and JSON name, e.g. "p_Ty+0.05", "ball0.12-0.08"
  std::string label;  // for tables and figures, e.g. "p_Ty = +0.05"
  Eigen::Vector2d ballM = Eigen::Vector2d::Zero();
  Eigen::Vector2d targetM = Eigen::Vector2d::Zero();
};

/// The sweep names: table2, target-y, ball-grid.
const std::vector<std::string>& sweepNames();

/// The settings of a sweep, in the paper's order. Throws UsageError on an unknown name.
std::vector<ExperimentSetting> sweepSettings(const std::string& sweep);

/// A single setting's default name: "ball<x><y>-target<x><y>" with signed numbers.
std::string settingName(const Eigen::Vector2d& ballM, const Eigen::Vector2d& targetM);

}  // namespace naokick::tool

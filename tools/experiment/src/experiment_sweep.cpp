#include "naokick/experiment/experiment_sweep.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "naokick/tool/number_list.hpp"

namespace naokick::tool {

const std::vector<std::string>& sweepNames() {
  static const std::vector<std::string> names{"table2", "target-y", "ball-grid"};
  return names;
}

std::vector<ExperimentSetting> sweepSettings(const std::string& sweep) {
  std::vector<ExperimentSetting> out;
  if (sweep == "table2") {
    out.push_back({"table2", "Table II", {0.15, -0.05}, {2.0, 0.6}});
  } else if (sweep == "target-y") {
    for (const double ty : {-0.05, 0.05, 0.15, 0.25, 0.35, 0.45, 0.55}) {
      out.push_back({fmt::format("p_Ty{:+.2f}", ty),
                     fmt::format("p_Ty = {:+.2f}", ty),
                     {0.15, -0.05},
                     {1.7, ty}});
    }
  } else if (sweep == "ball-grid") {
    for (const double bx : {0.12, 0.15, 0.18}) {
      for (const double by : {-0.08, -0.05, -0.02}) {
        out.push_back({fmt::format("ball{:.2f}{:+.2f}", bx, by),
                       fmt::format("ball ({:.2f}, {:+.2f})", bx, by),
                       {bx, by},
                       {1.7, 0.55}});
      }
    }
  } else {
    throw UsageError(fmt::format("--sweep '{}': one of {}", sweep, fmt::join(sweepNames(), ", ")));
  }
  return out;
}

std::string settingName(const Eigen::Vector2d& b, const Eigen::Vector2d& t) {
  return fmt::format("ball{:+.3f}{:+.3f}-target{:+.3f}{:+.3f}", b.x(), b.y(), t.x(), t.y());
}

}  // namespace naokick::tool

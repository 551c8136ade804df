#pragma once
// The paper's Fig. 7 (training loss by iteration, log scale) and Fig. 8 (true against estimated
// ground positions) drawn with OpenCV and written as PNG. Not real-time safe.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "naokick/dms/training.hpp"

namespace naokick::tool {

/// One or more loss curves (e.g. gradient descent beside Adam) on one log-scale plot.
struct LossSeries {
  std::string label;
  std::vector<dms::LossPoint> curve;
};
void writeLossPlot(const std::vector<LossSeries>& series, const std::string& pngPath,
                   const std::string& title);

/// True positions (blue) and estimates (red), joined by a line, in {R} seen from above: x_R up
/// (forward), y_R to the left. Throws UsageError when the file cannot be written.
void writeScatterPlot(const std::vector<Eigen::Vector2d>& truth,
                      const std::vector<Eigen::Vector2d>& estimates, const std::string& pngPath,
                      const std::string& title);

}  // namespace naokick::tool

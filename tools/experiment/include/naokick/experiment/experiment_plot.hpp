#pragma once
// naokick-tool experiment: the paper's Fig. 11 (the rolling direction of each trial of one
// setting against θ), Fig. 12 (the target-y sweep: successes and mean ± std against θ per
// p_Ty) and Fig. 13 (the ball-grid sweep: successes per ball position), drawn with OpenCV as
// PNG. Each says it is simulated (MuJoCo), not a robot. Not real-time safe.

#include <string>
#include <vector>

#include "naokick/experiment/experiment_report.hpp"
#include "naokick/experiment/experiment_stats.hpp"

namespace naokick::tool {

struct SettingResult {
  ExperimentSetup setup;
  ExperimentSummary summary;
};

/// Fig. 11. Throws UsageError when the file cannot be written.
void writeDirectionPlot(const ExperimentSetup& setup, const ExperimentSummary& summary,
                        const std::vector<TrialRecord>& trials, const std::string& pngPath);

/// Fig. 12: one column per setting, in order, labelled by its target's y.
void writeTargetYPlot(const std::vector<SettingResult>& settings, const std::string& pngPath);

/// Fig. 13: one cell per ball position, x_R up and y_R to the left as seen from above.
void writeBallGridPlot(const std::vector<SettingResult>& settings, const std::string& pngPath);

}  // namespace naokick::tool

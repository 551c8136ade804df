#pragma once
// naokick-tool experiment: the paper's §IV.B measurement in the simulator — N kicks of one
// setting (or a sweep of the paper's settings), each a fresh fakelola --sim with the ball placed
// with a random error, the ball's rolling direction against the planned θ. Writes
// experiment.json (and sweep.json, a markdown table) and the paper's Fig. 11 / 12 / 13. See
// docs/experiments.md. Exit 0 when every trial ran and was recorded, whatever it did; 2 bad
// usage, a missing program or a bad config; 1 anything else.

#include <CLI/CLI.hpp>
#include <functional>

namespace naokick::tool {

void addExperimentCommand(CLI::App& app, std::function<int()>& run);

}  // namespace naokick::tool

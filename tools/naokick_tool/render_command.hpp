#pragma once
// naokick-tool render: a synthetic camera frame of an SPL field (ball, lines, goal) with its
// exact ground truth, as a PNG the robot's --images source reads.

#include <CLI/CLI.hpp>
#include <functional>

namespace naokick::tool {

void addRenderCommand(CLI::App& app, std::function<int()>& run);

}  // namespace naokick::tool

#pragma once
// naokick-tool's DMS commands: dms (one pixel → ground), dms-dataset, dms-train, dms-eval.

#include <CLI/CLI.hpp>
#include <functional>

namespace naokick::tool {

void addDmsCommands(CLI::App& app, std::function<int()>& run);

}  // namespace naokick::tool

#pragma once
// The plan-walk subcommand of naokick-tool.

#include <CLI/CLI.hpp>
#include <functional>

namespace naokick::tool {

/// Adds plan-walk to `app`; it sets `run` to its action when it is the one chosen.
void addWalkCommands(CLI::App& app, std::function<int()>& run);

}  // namespace naokick::tool

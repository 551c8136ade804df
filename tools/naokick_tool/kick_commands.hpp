#pragma once
// The plan-kick subcommand of naokick-tool.

#include <CLI/CLI.hpp>
#include <functional>

namespace naokick::tool {

/// Adds plan-kick to `app`; it sets `run` to its action when it is the one chosen.
void addKickCommands(CLI::App& app, std::function<int()>& run);

}  // namespace naokick::tool

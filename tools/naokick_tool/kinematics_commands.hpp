#pragma once
// The fk, ik and com subcommands of naokick-tool.

#include <CLI/CLI.hpp>
#include <functional>

namespace naokick::tool {

/// Adds fk, ik and com to `app`; each sets `run` to its action when it is the one chosen.
void addKinematicsCommands(CLI::App& app, std::function<int()>& run);

}  // namespace naokick::tool

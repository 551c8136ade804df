#pragma once
// naokick-tool jitter: does the loop keep LoLA's 12 ms deadline on this machine, idle or
// loaded, and how far is it from the OS's own wake-up floor (cyclictest)? See docs/jitter.md.
// Exit 0 pass, 1 more missed cycles than --max-missed-fraction (or a failed run), 2 usage or a
// missing program.

#include <CLI/CLI.hpp>
#include <functional>

namespace naokick::tool {

void addJitterCommand(CLI::App& app, std::function<int()>& run);

}  // namespace naokick::tool

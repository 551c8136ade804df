#pragma once
// The command line's lists of numbers: config::parseNumberList, with its error as a UsageError
// so that main() exits 2 on it like on any other bad usage.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace naokick::tool {

/// A bad command-line value; main() prints it and exits 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Exactly `count` comma-separated finite numbers; throws UsageError naming `what`.
std::vector<double> parseNumberList(const std::string& text, std::size_t count,
                                    const std::string& what);

}  // namespace naokick::tool

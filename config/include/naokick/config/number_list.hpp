#pragma once
// "0.1, -0.2,3e-2" → numbers: the lists of numbers given on the command line (positions,
// joint angles), read strictly, with an error message a person can act on.

#include <cstddef>
#include <stdexcept>
#include <string_view>
#include <vector>

namespace naokick::config {

/// A list of numbers that is not what was asked for. The message starts with the option it was
/// given for and says what is wrong: which item is not a number or not finite, or how many
/// numbers there were and how many were expected.
class NumberListError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// Exactly `count` comma-separated finite numbers (blanks around an item are allowed, a leading
/// '+' too). `what` names the option in the error, e.g. "--ball (x,y in m)". Throws
/// NumberListError. Not real-time safe (allocates).
std::vector<double> parseNumberList(std::string_view text, std::size_t count,
                                    std::string_view what);

}  // namespace naokick::config

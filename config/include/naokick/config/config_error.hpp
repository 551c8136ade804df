#pragma once
#include <stdexcept>
#include <string>

namespace naokick::config {

/// A config file that is missing, unreadable or wrong. The message names the file and the key.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace naokick::config

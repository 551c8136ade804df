#pragma once
// What the config targets share: a scratch folder the input is written into as a config file
// (the readers take paths), and the rule that a bad file may only be refused with
// config::ConfigError (config_error.hpp); any other exception is a finding.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>

#include "naokick/config/config_error.hpp"

namespace naokick::fuzz {

/// A folder of its own under the temp directory, removed at a normal exit.
class ScratchConfig {
 public:
  explicit ScratchConfig(std::string fileName);
  ~ScratchConfig();
  ScratchConfig(const ScratchConfig&) = delete;
  ScratchConfig& operator=(const ScratchConfig&) = delete;

  /// Writes the input as the file; returns its path.
  const std::filesystem::path& write(const std::uint8_t* data, std::size_t size) const;
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
  std::filesystem::path file_;
};

/// Runs `read`; ConfigError is the documented refusal, anything else aborts with its message.
template <typename Read>
void expectOnlyConfigError(Read&& read) {
  try {
    read();
  } catch (const config::ConfigError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz invariant broken: not a ConfigError: %s\n", e.what());
    std::abort();
  }
}

}  // namespace naokick::fuzz

// config::defaultConfigDir(): $NAOKICK_CONFIG_DIR first (the bundle's launcher sets it, since
// there the running executable is the bundled loader), else <executable>/../config.

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <optional>
#include <string>

#include "naokick/config/config_dir.hpp"

namespace naokick::config {
namespace {

/// Sets or unsets NAOKICK_CONFIG_DIR for one test and puts the caller's value back.
class ConfigDirVariable {
 public:
  explicit ConfigDirVariable(const char* value) {
    if (const char* old = std::getenv(kName)) saved_ = old;
    if (value != nullptr) {
      ::setenv(kName, value, 1);
    } else {
      ::unsetenv(kName);
    }
  }
  ~ConfigDirVariable() {
    if (saved_) {
      ::setenv(kName, saved_->c_str(), 1);
    } else {
      ::unsetenv(kName);
    }
  }
  ConfigDirVariable(const ConfigDirVariable&) = delete;
  ConfigDirVariable& operator=(const ConfigDirVariable&) = delete;

 private:
  static constexpr const char* kName = "NAOKICK_CONFIG_DIR";
  std::optional<std::string> saved_;
};

std::filesystem::path besideExecutable() {
  return std::filesystem::read_symlink("/proc/self/exe").parent_path().parent_path() / "config";
}

TEST(DefaultConfigDir, UsesTheVariableWhenSet) {
  ConfigDirVariable v("/opt/naokick-1234/config");
  EXPECT_EQ(defaultConfigDir(), std::filesystem::path("/opt/naokick-1234/config"));
}

TEST(DefaultConfigDir, FallsBackToTheExecutableWhenUnset) {
  ConfigDirVariable v(nullptr);
  EXPECT_EQ(defaultConfigDir(), besideExecutable());
}

TEST(DefaultConfigDir, TreatsAnEmptyVariableAsUnset) {
  ConfigDirVariable v("");
  EXPECT_EQ(defaultConfigDir(), besideExecutable());
}

}  // namespace
}  // namespace naokick::config

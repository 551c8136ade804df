#pragma once
// A fresh empty folder under the system temp folder, removed with everything in it.

#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace naokick::test {

class TempDir {
 public:
  /// `prefix` names the folder (naokick_<prefix>_<pid>_<n>), so a leftover says whose it was.
  explicit TempDir(const std::string& prefix = "test") {
    static int counter = 0;
    path_ =
        std::filesystem::temp_directory_path() /
        ("naokick_" + prefix + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

}  // namespace naokick::test

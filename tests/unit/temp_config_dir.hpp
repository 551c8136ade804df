#pragma once
// A copy of the shipped config folder (NAOKICK_CONFIG_DIR) in a fresh temporary folder of its
// own, in which a test may rewrite or break files to check the errors a loader gives. The folder
// is removed when the object goes.

#include <gtest/gtest.h>
#include <stdlib.h>  // mkdtemp

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>

namespace naokick::test {

class TempConfigDir {
 public:
  /// Copies every file of NAOKICK_CONFIG_DIR (not its sub-folders: they hold the library's code).
  TempConfigDir() {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "naokick-config-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr)
      throw std::runtime_error("cannot make a temp folder from " + pattern + ": " +
                               std::strerror(errno));
    path_ = pattern;
    for (const auto& entry : std::filesystem::directory_iterator(shipped())) {
      if (entry.is_regular_file())
        std::filesystem::copy_file(entry.path(), path_ / entry.path().filename());
    }
  }
  ~TempConfigDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempConfigDir(const TempConfigDir&) = delete;
  TempConfigDir& operator=(const TempConfigDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  /// The file `name` in this folder.
  std::filesystem::path file(const std::string& name) const { return path_ / name; }

  std::string read(const std::string& name) const {
    std::ifstream in(file(name));
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream out(file(name), std::ios::trunc);
    out << text;
    if (!out.flush()) ADD_FAILURE() << "cannot write " << file(name);
  }
  /// Replaces the first `from` in file `name` by `to`. When `from` is not in the file, fails the
  /// test, changes nothing and returns false.
  bool replace(const std::string& name, const std::string& from, const std::string& to) const {
    std::string text = read(name);
    const auto at = text.find(from);
    if (at == std::string::npos) {
      ADD_FAILURE() << "'" << from << "' is not in " << name;
      return false;
    }
    text.replace(at, from.size(), to);
    write(name, text);
    return true;
  }
  /// Copies the shipped sub-folder `name` (e.g. "dms", the networks' weights) in as well.
  void copyShippedFolder(const std::string& name) const {
    std::filesystem::copy(shipped() / name, file(name), std::filesystem::copy_options::recursive);
  }
  /// Writes `text` to `name` below this folder, making the folders on the way (an override
  /// folder's file, say "robots/head/TEST/camera.yaml").
  void writeNew(const std::string& name, const std::string& text) const {
    std::filesystem::create_directories(file(name).parent_path());
    write(name, text);
  }
  /// Copies the shipped file `name` again, undoing write() and replace().
  void restore(const std::string& name) const {
    std::filesystem::copy_file(shipped() / name, file(name),
                               std::filesystem::copy_options::overwrite_existing);
  }

 private:
  static std::filesystem::path shipped() { return NAOKICK_CONFIG_DIR; }

  std::filesystem::path path_;
};

}  // namespace naokick::test

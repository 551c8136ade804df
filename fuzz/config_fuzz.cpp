#include "config_fuzz.hpp"

#include <fstream>
#include <system_error>

#include "fuzz_check.hpp"

namespace naokick::fuzz {

ScratchConfig::ScratchConfig(std::string fileName) {
  std::string pattern = (std::filesystem::temp_directory_path() / "naokick-fuzz-XXXXXX").string();
  check(mkdtemp(pattern.data()) != nullptr, "cannot make a scratch folder");
  dir_ = pattern;
  file_ = dir_ / fileName;
}

ScratchConfig::~ScratchConfig() {
  std::error_code ignored;
  std::filesystem::remove_all(dir_, ignored);
}

const std::filesystem::path& ScratchConfig::write(const std::uint8_t* data,
                                                  std::size_t size) const {
  std::ofstream out(file_, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  check(!out.fail(), "cannot write the scratch config file");
  return file_;
}

}  // namespace naokick::fuzz

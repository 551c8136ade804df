#pragma once
// Reads the byte-exact LoLA fixture frames from shared/fixtures.

#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace naokick::test {

inline std::string fixturePath(const std::string& name) {
  return std::string(NAOKICK_FIXTURES_DIR) + "/" + name;
}

inline std::vector<char> readBytes(const std::string& name) {
  std::ifstream in(fixturePath(name), std::ios::binary);
  if (!in) throw std::runtime_error("cannot open fixture " + fixturePath(name));
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline nlohmann::json readJson(const std::string& name) {
  std::ifstream in(fixturePath(name));
  if (!in) throw std::runtime_error("cannot open fixture " + fixturePath(name));
  return nlohmann::json::parse(in);
}

}  // namespace naokick::test

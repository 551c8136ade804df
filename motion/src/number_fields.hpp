#pragma once
// A config section's plain numbers as a table, one row a key: where it goes and its range. The
// loaders of motion.yaml's sections list their keys instead of repeating the read for each.
// A number whose range depends on another value, or that is checked further, is read on its own.
// Not real-time safe.

#include <initializer_list>

#include "naokick/config/yaml_reader.hpp"

namespace naokick::motion {

/// One number of the config struct `Config`: its key, its member and lo ≤ value ≤ hi.
template <class Config>
struct NumberField {
  const char* key;
  double Config::*member;
  double lo;
  double hi;
};

/// Reads `fields` from `node` into `c`, in the order given: the first that is missing, not a
/// number or out of its range throws config::ConfigError naming the file and key.
template <class Config>
void readNumbers(const config::YamlNode& node, Config& c,
                 std::initializer_list<NumberField<Config>> fields) {
  for (const NumberField<Config>& f : fields) c.*f.member = node.number(f.key, f.lo, f.hi);
}

}  // namespace naokick::motion

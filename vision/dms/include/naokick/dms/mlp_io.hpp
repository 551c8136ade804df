#pragma once
// The DMS weight file (YAML): format name and version, layer sizes, activations, the
// normalisation and every layer's W (rows) and b. See docs/dms-network.md.

#include <filesystem>
#include <string>

#include "naokick/dms/mlp.hpp"

namespace naokick::dms {

inline constexpr const char* kWeightFormat = "naokick-dms-mlp";
inline constexpr int kWeightFormatVersion = 1;

/// The weight file's text (17 significant digits: loads back bit-identical).
std::string toYaml(const Mlp& net);
/// Writes toYaml(net); throws config::ConfigError if the file cannot be written.
void saveMlp(const Mlp& net, const std::filesystem::path& file);
/// Reads a weight file; a missing or malformed field, an unknown format/version/activation or
/// a wrong matrix shape is a config::ConfigError naming the file and the key.
Mlp loadMlp(const std::filesystem::path& file);

}  // namespace naokick::dms

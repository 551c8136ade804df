#include "naokick/dms/mlp_io.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <stdexcept>

#include "naokick/config/config_error.hpp"
#include "naokick/config/yaml_reader.hpp"

namespace naokick::dms {

namespace {

using config::ConfigError;

void emitVector(YAML::Emitter& out, const Vec& v) {
  out << YAML::Flow << YAML::BeginSeq;
  for (int i = 0; i < v.size(); ++i) out << v[i];
  out << YAML::EndSeq;
}

void emitNormalisation(YAML::Emitter& out, const char* key, const Normalisation& nm) {
  out << YAML::Key << key << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "mean" << YAML::Value;
  emitVector(out, nm.mean);
  out << YAML::Key << "std" << YAML::Value;
  emitVector(out, nm.std);
  out << YAML::EndMap;
}

/// Errors name the file and the full key path, like config::YamlNode.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw ConfigError(fmt::format("{}: {}: {}", file_, key, what));
  }

  YAML::Node child(const YAML::Node& parent, const std::string& parentKey,
                   const std::string& key) const {
    const std::string path = parentKey.empty() ? key : parentKey + "." + key;
    if (!parent.IsMap()) fail(parentKey.empty() ? "(top)" : parentKey, "is not a map");
    YAML::Node c = parent[key];
    if (!c) fail(path, "missing");
    return c;
  }

  std::string text(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(key, "is not a scalar");
    return n.as<std::string>();
  }

  int integer(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(key, "is not an integer");
    try {
      return n.as<int>();
    } catch (const YAML::Exception&) {
      fail(key, fmt::format("'{}' is not an integer", n.as<std::string>()));
    }
  }

  double number(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(key, "is not a number");
    double v = 0.0;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(key, fmt::format("'{}' is not a number", n.as<std::string>()));
    }
    if (!std::isfinite(v)) fail(key, "is not finite");
    return v;
  }

  Vec vector(const YAML::Node& n, const std::string& key, int size) const {
    if (!n.IsSequence()) fail(key, "is not a list of numbers");
    if (static_cast<int>(n.size()) != size) {
      fail(key, fmt::format("has {} entries, expected {}", n.size(), size));
    }
    Vec v(size);
    for (int i = 0; i < size; ++i) v[i] = number(n[i], fmt::format("{}[{}]", key, i));
    return v;
  }

  Mat matrix(const YAML::Node& n, const std::string& key, int rows, int cols) const {
    if (!n.IsSequence()) fail(key, "is not a list of rows");
    if (static_cast<int>(n.size()) != rows) {
      fail(key, fmt::format("has {} rows, expected {}×{}", n.size(), rows, cols));
    }
    Mat m(rows, cols);
    for (int r = 0; r < rows; ++r)
      m.row(r) = vector(n[r], fmt::format("{}[{}]", key, r), cols).transpose();
    return m;
  }

  Normalisation normalisation(const YAML::Node& parent, const std::string& key, int size) const {
    const YAML::Node n = child(parent, "normalisation", key);
    const std::string path = "normalisation." + key;
    Normalisation nm{vector(child(n, path, "mean"), path + ".mean", size),
                     vector(child(n, path, "std"), path + ".std", size)};
    for (int i = 0; i < size; ++i) {
      if (nm.std[i] <= 0.0) fail(fmt::format("{}.std[{}]", path, i), "must be positive");
    }
    return nm;
  }

 private:
  std::string file_;
};

}  // namespace

std::string toYaml(const Mlp& net) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << kWeightFormat;
  out << YAML::Key << "version" << YAML::Value << kWeightFormatVersion;
  out << YAML::Key << "sizes" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const int s : net.sizes()) out << s;
  out << YAML::EndSeq;
  out << YAML::Key << "hidden_activation" << YAML::Value << "relu";
  out << YAML::Key << "output_activation" << YAML::Value << "linear";
  out << YAML::Key << "normalisation" << YAML::Value << YAML::BeginMap;
  emitNormalisation(out, "input", net.inputNormalisation());
  emitNormalisation(out, "output", net.outputNormalisation());
  out << YAML::EndMap;
  out << YAML::Key << "layers" << YAML::Value << YAML::BeginSeq;
  for (int l = 0; l < net.layerCount(); ++l) {
    out << YAML::BeginMap << YAML::Key << "W" << YAML::Value << YAML::BeginSeq;
    const Mat& w = net.weights(l);
    for (int r = 0; r < w.rows(); ++r) emitVector(out, w.row(r).transpose());
    out << YAML::EndSeq << YAML::Key << "b" << YAML::Value;
    emitVector(out, net.bias(l));
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

void saveMlp(const Mlp& net, const std::filesystem::path& file) {
  std::ofstream f(file);
  if (!f) throw ConfigError(fmt::format("{}: cannot open for writing", file.string()));
  f << "# naokick DMS network weights (docs/dms-network.md)\n" << toYaml(net);
  if (!f.flush()) throw ConfigError(fmt::format("{}: write failed", file.string()));
}

Mlp loadMlp(const std::filesystem::path& file) {
  const config::YamlNode top = config::YamlNode::load(file);  // missing file / not YAML
  const Reader rd(file.string());
  const YAML::Node& root = top.node();
  try {
    const std::string format = rd.text(rd.child(root, "", "format"), "format");
    if (format != kWeightFormat) {
      rd.fail("format", fmt::format("'{}' is not '{}'", format, kWeightFormat));
    }
    const int version = rd.integer(rd.child(root, "", "version"), "version");
    if (version != kWeightFormatVersion) {
      rd.fail("version", fmt::format("{} is not supported (this build reads {})", version,
                                     kWeightFormatVersion));
    }
    const YAML::Node sizesNode = rd.child(root, "", "sizes");
    if (!sizesNode.IsSequence() || sizesNode.size() < 2) {
      rd.fail("sizes", "is not a list of at least 2 layer sizes");
    }
    std::vector<int> sizes;
    for (std::size_t i = 0; i < sizesNode.size(); ++i) {
      const std::string key = fmt::format("sizes[{}]", i);
      const int s = rd.integer(sizesNode[i], key);
      if (s < 1 || s > kMaxWidth) rd.fail(key, fmt::format("{} is outside [1, {}]", s, kMaxWidth));
      sizes.push_back(s);
    }
    const std::string hidden =
        rd.text(rd.child(root, "", "hidden_activation"), "hidden_activation");
    if (hidden != "relu") rd.fail("hidden_activation", fmt::format("'{}' is not relu", hidden));
    const std::string output =
        rd.text(rd.child(root, "", "output_activation"), "output_activation");
    if (output != "linear") rd.fail("output_activation", fmt::format("'{}' is not linear", output));

    Mlp net(sizes);
    const YAML::Node norm = rd.child(root, "", "normalisation");
    const Normalisation in = rd.normalisation(norm, "input", net.inputSize());
    const Normalisation out = rd.normalisation(norm, "output", net.outputSize());
    net.setNormalisation(in, out);

    const YAML::Node layers = rd.child(root, "", "layers");
    if (!layers.IsSequence()) rd.fail("layers", "is not a list");
    if (static_cast<int>(layers.size()) != net.layerCount()) {
      rd.fail("layers",
              fmt::format("has {} layers, sizes ask for {}", layers.size(), net.layerCount()));
    }
    for (int l = 0; l < net.layerCount(); ++l) {
      const std::string key = fmt::format("layers[{}]", l);
      const YAML::Node layer = layers[static_cast<std::size_t>(l)];
      const int rows = sizes[static_cast<std::size_t>(l) + 1];
      const int cols = sizes[static_cast<std::size_t>(l)];
      net.weights(l) = rd.matrix(rd.child(layer, key, "W"), key + ".W", rows, cols);
      net.bias(l) = rd.vector(rd.child(layer, key, "b"), key + ".b", rows);
    }
    return net;
  } catch (const YAML::Exception& e) {
    throw ConfigError(fmt::format("{}: malformed weight file: {}", file.string(), e.what()));
  }
}

}  // namespace naokick::dms

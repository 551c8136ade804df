// The DMS weight file: save → load gives the same network bit for bit, and every broken field
// is a ConfigError that names the file and the key.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "naokick/config/config_error.hpp"
#include "naokick/dms/mlp_io.hpp"
#include "naokick/dms/training.hpp"
#include "test_dms_data.hpp"

namespace naokick::dms {
namespace {

Mlp trainedNet(const std::vector<int>& sizes = Mlp::paperSizes()) {
  Eigen::MatrixXd in;
  Eigen::MatrixXd out;
  test::makeSet(100, 5, in, out);
  if (sizes.front() == 4) {
    Eigen::MatrixXd in4(in.rows(), 4);
    in4 << in, in.col(0) * 0.001, in.col(1) * -0.002;
    in = in4;
  }
  Mlp net(sizes);
  TrainOptions o;
  o.optimizer = Optimizer::Adam;
  o.iterations = 100;
  train(net, in, out, o);
  return net;
}

// One name per process: ctest -j runs each test in its own process, side by side.
std::filesystem::path tempFile(const std::string& name) {
  return std::filesystem::temp_directory_path() / (std::to_string(::getpid()) + "_" + name);
}

TEST(DmsIo, RoundTripIsIdentical) {
  for (const auto& sizes : {Mlp::paperSizes(), std::vector<int>{4, 8, 16, 8, 2}}) {
    const Mlp net = trainedNet(sizes);
    const auto p = tempFile("naokick_dms_roundtrip.yaml");
    saveMlp(net, p);
    const Mlp back = loadMlp(p);
    EXPECT_EQ(back.sizes(), net.sizes());
    for (int l = 0; l < net.layerCount(); ++l) {
      EXPECT_EQ(back.weights(l), net.weights(l));
      EXPECT_EQ(back.bias(l), net.bias(l));
    }
    EXPECT_EQ(back.inputNormalisation().mean, net.inputNormalisation().mean);
    EXPECT_EQ(back.inputNormalisation().std, net.inputNormalisation().std);
    EXPECT_EQ(back.outputNormalisation().mean, net.outputNormalisation().mean);
    EXPECT_EQ(back.outputNormalisation().std, net.outputNormalisation().std);
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> d(0.0, 640.0);
    for (int k = 0; k < 100; ++k) {
      Eigen::VectorXd x(net.inputSize());
      for (int i = 0; i < x.size(); ++i) x[i] = d(rng);
      const Eigen::Vector2d a = net.infer(x);
      const Eigen::Vector2d b = back.infer(x);
      EXPECT_EQ(a.x(), b.x());
      EXPECT_EQ(a.y(), b.y());
    }
    EXPECT_EQ(toYaml(back), toYaml(net));
    std::filesystem::remove(p);
  }
}

class DmsIoBroken : public ::testing::Test {
 protected:
  void SetUp() override { good = toYaml(trainedNet()); }
  /// Replaces the first match of `pattern` in the good file, loads it, and expects an error
  /// naming the file and `key`.
  void expectError(const std::string& pattern, const std::string& replacement,
                   const std::string& key) {
    const std::string text = std::regex_replace(good, std::regex(pattern), replacement,
                                                std::regex_constants::format_first_only);
    ASSERT_NE(text, good) << "pattern " << pattern << " did not match";
    const auto p = tempFile("naokick_dms_broken.yaml");
    std::ofstream(p) << text;
    try {
      loadMlp(p);
      ADD_FAILURE() << "no error for " << pattern << " → " << replacement;
    } catch (const config::ConfigError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("naokick_dms_broken.yaml"), std::string::npos) << what;
      EXPECT_NE(what.find(key), std::string::npos) << "expected '" << key << "' in: " << what;
    }
    std::filesystem::remove(p);
  }
  std::string good;
};

TEST_F(DmsIoBroken, MissingFileAndNotYaml) {
  EXPECT_THROW(loadMlp(tempFile("naokick_dms_no_such_file.yaml")), config::ConfigError);
  expectError("^format:", "format: [", "naokick_dms_broken.yaml");
}

TEST_F(DmsIoBroken, Header) {
  expectError("format: naokick-dms-mlp", "format: something-else", "format");
  expectError("format: naokick-dms-mlp\n", "", "format: missing");
  expectError("version: 1", "version: 2", "version");
  expectError("version: 1", "version: one", "version");
  expectError("hidden_activation: relu", "hidden_activation: tanh", "hidden_activation");
  expectError("output_activation: linear", "output_activation: relu", "output_activation");
}

TEST_F(DmsIoBroken, Sizes) {
  expectError("sizes: \\[2, 4, 8, 4, 2\\]", "sizes: [2, 4, 99, 4, 2]", "sizes[2]");
  expectError("sizes: \\[2, 4, 8, 4, 2\\]", "sizes: [2, 4, x, 4, 2]", "sizes[2]");
  expectError("sizes: \\[2, 4, 8, 4, 2\\]", "sizes: 5", "sizes");
  // a size the matrices do not have
  expectError("sizes: \\[2, 4, 8, 4, 2\\]", "sizes: [2, 4, 7, 4, 2]", "layers[1].W");
  expectError("sizes: \\[2, 4, 8, 4, 2\\]", "sizes: [2, 4, 8, 2]", "layers");
}

TEST_F(DmsIoBroken, Normalisation) {
  expectError("mean: \\[[^\\]]*\\]", "mean: [1.0]", "normalisation.input.mean");
  expectError("std: \\[[^,]*,", "std: [-1,", "normalisation.input.std[0]");
  expectError("std: \\[[^,]*,", "std: [abc,", "normalisation.input.std[0]");
  expectError("  output:\n", "  outputs:\n", "normalisation.output: missing");
}

TEST_F(DmsIoBroken, Layers) {
  // the third row of layer 1's W gets an extra entry
  expectError("(W:\\n(?:[^\\n]*\\n){0}[^W]*?W:\\n(?:\\s*- \\[[^\\n]*\\]\\n){2}\\s*- \\[)",
              "$1 0.5, ", "layers[1].W[2]");
  expectError("b: \\[[^\\]]*\\]", "b: [1, 2]", "layers[0].b");
  expectError("b: \\[[^,]*,", "b: [.nan,", "layers[0].b[0]");
  expectError("- W:", "- V:", "layers[0].W: missing");
}

}  // namespace
}  // namespace naokick::dms

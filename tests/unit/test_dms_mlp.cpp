// The DMS MLP: shapes, forward pass (eqs. (1)-(2)), normalisation, and backpropagation checked
// against central finite differences.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "naokick/dms/mlp.hpp"
#include "naokick/dms/training.hpp"
#include "test_dms_data.hpp"

namespace naokick::dms {
namespace {

TEST(DmsMlp, PaperNetworkShape) {
  const Mlp net;
  EXPECT_EQ(net.sizes(), (std::vector<int>{2, 4, 8, 4, 2}));
  EXPECT_EQ(net.layerCount(), 4);
  EXPECT_EQ(net.weights(0).rows(), 4);
  EXPECT_EQ(net.weights(0).cols(), 2);
  EXPECT_EQ(net.weights(3).rows(), 2);
  EXPECT_EQ(net.weights(3).cols(), 4);
  EXPECT_EQ(net.parameterCount(), (2 * 4 + 4) + (4 * 8 + 8) + (8 * 4 + 4) + (4 * 2 + 2));
}

TEST(DmsMlp, RejectsBadSizes) {
  EXPECT_THROW(Mlp({2}), std::invalid_argument);
  EXPECT_THROW(Mlp({2, 0, 2}), std::invalid_argument);
  EXPECT_THROW(Mlp({2, kMaxWidth + 1, 2}), std::invalid_argument);
  EXPECT_NO_THROW(Mlp({4, kMaxWidth, 2}));
}

TEST(DmsMlp, HeInitialisationIsDeterministicAndScaled) {
  Mlp a({4, 16, 16, 2});
  Mlp b({4, 16, 16, 2});
  a.initHe(7);
  b.initHe(7);
  for (int l = 0; l < a.layerCount(); ++l) EXPECT_EQ(a.weights(l), b.weights(l));
  b.initHe(8);
  EXPECT_NE(a.weights(0), b.weights(0));
  // layer 1 is 16×16 with fan-in 16: sample std ≈ sqrt(2/16) ≈ 0.354
  const Mat& w = a.weights(1);
  const double sd = std::sqrt(w.array().square().mean());
  EXPECT_NEAR(sd, std::sqrt(2.0 / 16.0), 0.08);
  EXPECT_TRUE(a.bias(1).isZero());
}

TEST(DmsMlp, ForwardPassIsReluHiddenLinearOutput) {
  Mlp net({2, 3, 2});
  net.weights(0) << 1.0, 0.0,  //
      0.0, 1.0,                //
      -1.0, -1.0;
  net.bias(0) << 0.0, -0.5, 0.0;
  net.weights(1) << 1.0, 2.0, 3.0,  //
      -1.0, 0.0, 1.0;
  net.bias(1) << 0.1, -0.2;
  // hidden: relu(1, 1.5, -3) = (1, 1.5, 0); output: (1 + 3 + 0 + 0.1, -1 + 0 - 0.2)
  const Eigen::Vector2d y = net.infer(Eigen::Vector2d(1.0, 2.0));
  EXPECT_DOUBLE_EQ(y.x(), 4.1);
  EXPECT_DOUBLE_EQ(y.y(), -1.2);
  // negative output stays negative: the output layer is linear
  const Eigen::Vector2d z = net.infer(Eigen::Vector2d(-1.0, -1.0));  // hidden (0, 0, 2)
  EXPECT_DOUBLE_EQ(z.x(), 6.1);
  EXPECT_DOUBLE_EQ(z.y(), 1.8);
}

TEST(DmsMlp, NormalisationWrapsTheNetwork) {
  Mlp net({2, 2});  // a single linear layer: y = W z + b
  net.weights(0).setIdentity();
  Normalisation in{Vec(Eigen::Vector2d(10.0, 20.0)), Vec(Eigen::Vector2d(2.0, 4.0))};
  Normalisation out{Vec(Eigen::Vector2d(1.0, -1.0)), Vec(Eigen::Vector2d(0.5, 3.0))};
  net.setNormalisation(in, out);
  const Eigen::Vector2d y = net.infer(Eigen::Vector2d(12.0, 12.0));  // z = (1, -2)
  EXPECT_DOUBLE_EQ(y.x(), 1.0 + 0.5 * 1.0);
  EXPECT_DOUBLE_EQ(y.y(), -1.0 + 3.0 * -2.0);
}

TEST(DmsMlp, FitNormalisationUsesColumnMeanAndStd) {
  Mlp net({2, 2});
  Eigen::MatrixXd in(4, 2);
  in << 0, 5, 2, 5, 4, 5, 6, 5;  // second column constant → std stored as 1
  Eigen::MatrixXd out(4, 2);
  out << 1, 0, 1, 0, 3, 0, 3, 4;
  net.fitNormalisation(in, out);
  EXPECT_DOUBLE_EQ(net.inputNormalisation().mean[0], 3.0);
  EXPECT_DOUBLE_EQ(net.inputNormalisation().std[0], std::sqrt(5.0));
  EXPECT_DOUBLE_EQ(net.inputNormalisation().mean[1], 5.0);
  EXPECT_DOUBLE_EQ(net.inputNormalisation().std[1], 1.0);
  EXPECT_DOUBLE_EQ(net.outputNormalisation().mean[0], 2.0);
  EXPECT_DOUBLE_EQ(net.outputNormalisation().std[0], 1.0);
  EXPECT_DOUBLE_EQ(net.outputNormalisation().std[1], std::sqrt(3.0));
  EXPECT_THROW(net.fitNormalisation(in, out.leftCols(1)), std::invalid_argument);
  Normalisation bad{Vec(Eigen::Vector2d(0, 0)), Vec(Eigen::Vector2d(1, -1))};
  EXPECT_THROW(net.setNormalisation(bad, net.outputNormalisation()), std::invalid_argument);
}

TEST(DmsMlp, WrongInputSizeGivesNan) {
  Mlp net;
  const Eigen::Vector2d y = net.infer(Eigen::Vector4d(1, 2, 3, 4));
  EXPECT_TRUE(std::isnan(y.x()) && std::isnan(y.y()));
  Mlp three({2, 4, 3});
  EXPECT_TRUE(std::isnan(three.infer(Eigen::Vector2d(1, 2)).x()));
  Eigen::Vector3d out;
  three.evaluate(Eigen::Vector2d(1, 2), out);
  EXPECT_FALSE(std::isnan(out.z()));
}

/// Backpropagation against central differences, for every weight and bias.
void gradientCheck(const std::vector<int>& sizes, unsigned seed) {
  Mlp net(sizes);
  net.initHe(seed);
  std::mt19937 rng(seed);
  std::normal_distribution<double> nd(0.0, 1.0);
  for (int l = 0; l < net.layerCount(); ++l) {
    for (int i = 0; i < net.bias(l).size(); ++i) net.bias(l)[i] = 0.1 * nd(rng);
  }
  const int n = 23;
  Eigen::MatrixXd in(n, net.inputSize());
  Eigen::MatrixXd out(n, net.outputSize());
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < in.cols(); ++c) in(r, c) = 100.0 + 50.0 * nd(rng);
    for (int c = 0; c < out.cols(); ++c) out(r, c) = 0.3 * nd(rng) - 1.0;
  }
  net.fitNormalisation(in, out);

  Gradient g;
  lossAndGradient(net, in, out, &g);
  ASSERT_EQ(static_cast<int>(g.dW.size()), net.layerCount());
  // five-point central differences: O(h⁴) truncation, round-off ~ 1e-16·L/h ≈ 1e-11
  const double h = 1e-5;
  double worst = 0.0;
  int checked = 0;
  auto check = [&](double& x, double analytic, const std::string& what) {
    const double x0 = x;
    auto lossAt = [&](double v) {
      x = v;
      return lossAndGradient(net, in, out, nullptr);
    };
    const double numeric =
        (-lossAt(x0 + 2 * h) + 8 * lossAt(x0 + h) - 8 * lossAt(x0 - h) + lossAt(x0 - 2 * h)) /
        (12.0 * h);
    x = x0;
    // relative, with a floor so that exactly-zero gradients (dead units) compare absolutely
    const double rel =
        std::abs(analytic - numeric) / std::max({std::abs(analytic), std::abs(numeric), 1e-4});
    worst = std::max(worst, rel);
    ++checked;
    EXPECT_LT(rel, 1e-6) << what << ": backprop " << analytic << " vs numeric " << numeric;
  };
  for (int l = 0; l < net.layerCount(); ++l) {
    for (int r = 0; r < net.weights(l).rows(); ++r) {
      for (int c = 0; c < net.weights(l).cols(); ++c) {
        check(net.weights(l)(r, c), g.dW[static_cast<std::size_t>(l)](r, c),
              fmt::format("W{}({},{})", l, r, c));
      }
      check(net.bias(l)[r], g.db[static_cast<std::size_t>(l)][r], fmt::format("b{}({})", l, r));
    }
  }
  EXPECT_EQ(checked, net.parameterCount());
  ::testing::Test::RecordProperty("worst_relative_error", std::to_string(worst));
}

TEST(DmsMlp, GradientCheckPaperNetwork) { gradientCheck(Mlp::paperSizes(), 3); }
TEST(DmsMlp, GradientCheckHeadAngleNetwork) { gradientCheck({4, 8, 12, 6, 2}, 11); }

}  // namespace
}  // namespace naokick::dms

#include "naokick/dms/mlp.hpp"

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

namespace naokick::dms {

namespace {
Normalisation identity(int n) { return Normalisation{Vec::Zero(n), Vec::Ones(n)}; }

void checkNormalisation(const Normalisation& nm, int n, const char* which) {
  if (nm.mean.size() != n || nm.std.size() != n) {
    throw std::invalid_argument(std::string(which) + " normalisation has the wrong size");
  }
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(nm.mean[i]) || !std::isfinite(nm.std[i]) || nm.std[i] <= 0.0) {
      throw std::invalid_argument(std::string(which) +
                                  " normalisation needs finite means and positive stds");
    }
  }
}
}  // namespace

Mlp::Mlp(std::vector<int> sizes) : sizes_(std::move(sizes)) {
  if (sizes_.size() < 2) throw std::invalid_argument("an MLP needs at least 2 layer sizes");
  for (const int s : sizes_) {
    if (s < 1 || s > kMaxWidth) {
      throw std::invalid_argument("MLP layer size " + std::to_string(s) + " is outside [1, " +
                                  std::to_string(kMaxWidth) + "]");
    }
  }
  for (std::size_t l = 0; l + 1 < sizes_.size(); ++l) {
    weights_.push_back(Mat::Zero(sizes_[l + 1], sizes_[l]));
    biases_.push_back(Vec::Zero(sizes_[l + 1]));
  }
  inNorm_ = identity(inputSize());
  outNorm_ = identity(outputSize());
}

int Mlp::parameterCount() const {
  int n = 0;
  for (int l = 0; l < layerCount(); ++l) n += static_cast<int>(weights(l).size() + bias(l).size());
  return n;
}

void Mlp::initHe(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  for (int l = 0; l < layerCount(); ++l) {
    std::normal_distribution<double> dist(0.0,
                                          std::sqrt(2.0 / sizes_[static_cast<std::size_t>(l)]));
    Mat& w = weights(l);
    for (int c = 0; c < w.cols(); ++c) {
      for (int r = 0; r < w.rows(); ++r) w(r, c) = dist(rng);
    }
    bias(l).setZero();
  }
}

void Mlp::setNormalisation(const Normalisation& input, const Normalisation& output) {
  auto clean = [](Normalisation nm) {
    for (int i = 0; i < nm.std.size(); ++i) {
      if (std::isfinite(nm.std[i]) && nm.std[i] >= 0.0 && nm.std[i] < 1e-12) nm.std[i] = 1.0;
    }
    return nm;
  };
  const Normalisation in = clean(input);
  const Normalisation out = clean(output);
  checkNormalisation(in, inputSize(), "input");
  checkNormalisation(out, outputSize(), "output");
  inNorm_ = in;
  outNorm_ = out;
}

void Mlp::fitNormalisation(const Eigen::MatrixXd& inputs, const Eigen::MatrixXd& targets) {
  if (inputs.rows() == 0 || inputs.rows() != targets.rows() || inputs.cols() != inputSize() ||
      targets.cols() != outputSize()) {
    throw std::invalid_argument("fitNormalisation: inputs/targets have the wrong shape");
  }
  auto stats = [](const Eigen::MatrixXd& m) {
    const Eigen::VectorXd mean = m.colwise().mean().transpose();
    const Eigen::VectorXd var =
        (m.rowwise() - mean.transpose()).array().square().colwise().mean().transpose();
    return Normalisation{Vec(mean), Vec(var.array().sqrt().matrix())};
  };
  setNormalisation(stats(inputs), stats(targets));
}

void Mlp::evaluate(const Eigen::Ref<const Eigen::VectorXd>& input,
                   Eigen::Ref<Eigen::VectorXd> output) const noexcept {
  if (input.size() != inputSize() || output.size() != outputSize()) {
    output.setConstant(std::numeric_limits<double>::quiet_NaN());
    return;
  }
  Vec a = (input - inNorm_.mean).cwiseQuotient(inNorm_.std);
  Vec b;
  const int last = layerCount() - 1;
  for (int l = 0; l <= last; ++l) {
    const auto i = static_cast<std::size_t>(l);
    b.noalias() = weights_[i] * a;
    b += biases_[i];
    if (l < last) b = b.cwiseMax(0.0);  // ReLU on the hidden layers, linear output
    a.swap(b);
  }
  output = a.cwiseProduct(outNorm_.std) + outNorm_.mean;
}

Eigen::Vector2d Mlp::infer(const Eigen::Ref<const Eigen::VectorXd>& input) const noexcept {
  Eigen::Vector2d out = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  if (outputSize() == 2) evaluate(input, out);
  return out;
}

}  // namespace naokick::dms

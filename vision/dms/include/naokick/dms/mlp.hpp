#pragma once
// The DMS multilayer network (paper §II-B, eqs. (1)-(2)): y_l = ReLU(W_l y_{l-1} + b_l) for the
// hidden layers, y_L = W_L y_{L-1} + b_L for the output layer. Inputs and outputs are normalised
// per dimension with the training set's mean and standard deviation, which travel with the
// weights. Inference uses fixed-capacity Eigen types only, so it never allocates.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace naokick::dms {

/// The widest layer (input, hidden or output) the network supports.
inline constexpr int kMaxWidth = 16;

/// A column vector / matrix of at most kMaxWidth rows (and columns): stored inline, no heap.
using Vec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxWidth, 1>;
using Mat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxWidth, kMaxWidth>;

/// Per-dimension affine normalisation: z = (x - mean) / std.
struct Normalisation {
  Vec mean;
  Vec std;
};

class Mlp {
 public:
  /// The paper's network: 2 inputs (pixel x, y), hidden 4-8-4, 2 outputs (x_R, y_R).
  static std::vector<int> paperSizes() { return {2, 4, 8, 4, 2}; }

  /// `sizes` = {inputs, hidden..., outputs}; at least 2 entries, each in [1, kMaxWidth].
  /// Throws std::invalid_argument otherwise. Weights start at zero, normalisation at identity.
  explicit Mlp(std::vector<int> sizes = paperSizes());

  const std::vector<int>& sizes() const { return sizes_; }
  int inputSize() const { return sizes_.front(); }
  int outputSize() const { return sizes_.back(); }
  /// Number of weight layers (sizes().size() - 1).
  int layerCount() const { return static_cast<int>(weights_.size()); }
  /// Number of trainable parameters.
  int parameterCount() const;

  /// Layer l (0-based) maps sizes()[l] → sizes()[l+1]: W is sizes()[l+1] × sizes()[l].
  Mat& weights(int l) { return weights_.at(static_cast<std::size_t>(l)); }
  const Mat& weights(int l) const { return weights_.at(static_cast<std::size_t>(l)); }
  Vec& bias(int l) { return biases_.at(static_cast<std::size_t>(l)); }
  const Vec& bias(int l) const { return biases_.at(static_cast<std::size_t>(l)); }

  /// He initialisation (normal, std = sqrt(2 / fan_in)), biases zero; deterministic for a seed.
  void initHe(std::uint64_t seed);

  const Normalisation& inputNormalisation() const { return inNorm_; }
  const Normalisation& outputNormalisation() const { return outNorm_; }
  /// Sizes must match; a std below 1e-12 (a constant dimension) is stored as 1.
  /// Throws std::invalid_argument on a size mismatch or a non-positive / non-finite std.
  void setNormalisation(const Normalisation& input, const Normalisation& output);
  /// Mean and (population) std of each column of `inputs` (n × inputSize()) and `targets`
  /// (n × outputSize()); each row is one sample.
  void fitNormalisation(const Eigen::MatrixXd& inputs, const Eigen::MatrixXd& targets);

  /// Real-time safe: no allocation, no exceptions, no locks. `input` has inputSize() entries
  /// (in original units); writes outputSize() entries (original units) to `output`.
  /// A wrong input or output size fills `output` with NaN.
  void evaluate(const Eigen::Ref<const Eigen::VectorXd>& input,
                Eigen::Ref<Eigen::VectorXd> output) const noexcept;

  /// Real-time safe: the network's two outputs (e.g. x_R, y_R in metres) for one input.
  /// Precondition outputSize() == 2 and input.size() == inputSize(); otherwise NaN.
  Eigen::Vector2d infer(const Eigen::Ref<const Eigen::VectorXd>& input) const noexcept;

 private:
  std::vector<int> sizes_;
  std::vector<Mat> weights_;
  std::vector<Vec> biases_;
  Normalisation inNorm_;
  Normalisation outNorm_;
};

}  // namespace naokick::dms

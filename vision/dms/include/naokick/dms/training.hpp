#pragma once
// Training the DMS network (paper §II-B, eqs. (3)-(4)): full-batch gradient descent on the
// mean squared error with backpropagation, as in the paper; Adam beside it for comparison.
// Training runs offline (allocates freely); only Mlp::infer is real-time safe.

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "naokick/config/yaml_reader.hpp"
#include "naokick/dms/mlp.hpp"

namespace naokick::dms {

enum class Optimizer { GradientDescent, Adam };

/// "gd" / "adam" → out; returns false (out untouched) for an unknown name.
bool optimizerFromName(const std::string& name, Optimizer& out);
const char* optimizerName(Optimizer o);

struct TrainOptions {
  Optimizer optimizer = Optimizer::GradientDescent;
  double learningRate = 0.01;    // η in eq. (4) (or Adam's step size)
  int iterations = 100000;       // the paper's 100 000
  std::uint64_t seed = 1;        // He initialisation seed
  bool initialise = true;        // He-initialise first (false: continue from the current weights)
  bool fitNormalisation = true;  // compute the normalisation from the training set first
  double adamBeta1 = 0.9;
  double adamBeta2 = 0.999;
  double adamEpsilon = 1e-8;
  int recordEvery = 100;  // the loss curve keeps iteration 0, every k-th, and the last
  bool keepBest = true;   // end with the weights of the lowest training loss seen (else the last)
  /// Called every progressEvery iterations and after the last with (iteration, loss), for a
  /// progress bar. `iteration` counts completed updates (0 = before the first).
  std::function<void(int iteration, double loss)> progress;
  int progressEvery = 100;
};

/// Reads a training section (all keys optional, defaults as in TrainOptions):
///   optimizer: gd | adam, learning_rate, iterations, seed, record_every,
///   adam_beta1, adam_beta2, adam_epsilon.  Throws ConfigError naming the key.
TrainOptions readTrainOptions(const config::YamlNode& node);

struct LossPoint {
  int iteration;
  double loss;
};

struct TrainResult {
  std::vector<LossPoint> curve;  // training loss (normalised units) by iteration
  double initialLoss = 0.0;
  double finalLoss = 0.0;  // the loss after the last iteration
  double bestLoss = 0.0;   // the loss of the weights the network is left with
  int bestIteration = 0;
};

/// Gradient of the loss with respect to every weight and bias, shaped like the network.
struct Gradient {
  std::vector<Eigen::MatrixXd> dW;
  std::vector<Eigen::VectorXd> db;
};

/// The loss that training minimises: MSE over all samples and output dimensions in normalised
/// units, L = 1/(n·m) Σ_i Σ_j (ŷ_ij − y_ij)², with inputs and targets normalised by the
/// network's own normalisation. Rows are samples. Fills `grad` (backpropagation) if non-null.
double lossAndGradient(const Mlp& net, const Eigen::MatrixXd& inputs,
                       const Eigen::MatrixXd& targets, Gradient* grad);

/// Mean squared error in the targets' own units (1/(n·m) Σ (ŷ − y)²), via Mlp::evaluate.
double mse(const Mlp& net, const Eigen::MatrixXd& inputs, const Eigen::MatrixXd& targets);

/// Trains `net` full-batch on inputs (n × inputSize()) → targets (n × outputSize()).
/// Throws std::invalid_argument on a shape mismatch, an empty set or bad options.
TrainResult train(Mlp& net, const Eigen::MatrixXd& inputs, const Eigen::MatrixXd& targets,
                  const TrainOptions& options);

}  // namespace naokick::dms

#include "naokick/dms/training.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace naokick::dms {

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

struct Params {
  std::vector<MatrixXd> W;
  std::vector<VectorXd> b;
};

struct Workspace {
  std::vector<MatrixXd> Z;  // pre-activations per layer (m_l × n)
  std::vector<MatrixXd> A;  // activations per layer; A[0] unused (the input is passed apart)
  MatrixXd dA;
  MatrixXd dZ;
};

Params paramsOf(const Mlp& net) {
  Params p;
  for (int l = 0; l < net.layerCount(); ++l) {
    p.W.emplace_back(net.weights(l));
    p.b.emplace_back(net.bias(l));
  }
  return p;
}

void storeParams(const Params& p, Mlp& net) {
  for (int l = 0; l < net.layerCount(); ++l) {
    net.weights(l) = p.W[static_cast<std::size_t>(l)];
    net.bias(l) = p.b[static_cast<std::size_t>(l)];
  }
}

Gradient zeroGradient(const Params& p) {
  Gradient g;
  for (std::size_t l = 0; l < p.W.size(); ++l) {
    g.dW.push_back(MatrixXd::Zero(p.W[l].rows(), p.W[l].cols()));
    g.db.push_back(VectorXd::Zero(p.b[l].size()));
  }
  return g;
}

/// Rows are samples in `m`; returns the normalised data with columns as samples.
MatrixXd normalisedColumns(const MatrixXd& m, const Normalisation& nm) {
  const VectorXd mean = nm.mean;
  const VectorXd std = nm.std;
  return ((m.rowwise() - mean.transpose()).array().rowwise() / std.transpose().array())
      .matrix()
      .transpose();
}

void checkShapes(const Mlp& net, const MatrixXd& inputs, const MatrixXd& targets) {
  if (inputs.rows() == 0) throw std::invalid_argument("the training set is empty");
  if (inputs.rows() != targets.rows()) {
    throw std::invalid_argument(
        fmt::format("{} inputs but {} targets", inputs.rows(), targets.rows()));
  }
  if (inputs.cols() != net.inputSize() || targets.cols() != net.outputSize()) {
    throw std::invalid_argument(
        fmt::format("inputs are n×{} and targets n×{}, the network wants n×{} and n×{}",
                    inputs.cols(), targets.cols(), net.inputSize(), net.outputSize()));
  }
}

/// Forward pass over the batch (columns = samples), the normalised MSE, and backpropagation.
double lossGrad(const Params& p, const MatrixXd& X, const MatrixXd& Y, Gradient* g, Workspace& ws) {
  const std::size_t L = p.W.size();
  const double n = static_cast<double>(X.cols());
  const double m = static_cast<double>(Y.rows());
  ws.Z.resize(L);
  ws.A.resize(L + 1);
  for (std::size_t l = 0; l < L; ++l) {
    const MatrixXd& prev = l == 0 ? X : ws.A[l];
    ws.Z[l].noalias() = p.W[l] * prev;
    ws.Z[l].colwise() += p.b[l];
    if (l + 1 < L) {
      ws.A[l + 1] = ws.Z[l].cwiseMax(0.0);
    } else {
      ws.A[l + 1] = ws.Z[l];
    }
  }
  ws.dA = ws.A[L] - Y;  // the error E
  const double loss = ws.dA.squaredNorm() / (n * m);
  if (g == nullptr) return loss;
  ws.dA *= 2.0 / (n * m);  // ∂L/∂ŷ
  for (std::size_t k = L; k-- > 0;) {
    if (k + 1 < L) {
      ws.dZ = ws.dA.cwiseProduct((ws.Z[k].array() > 0.0).cast<double>().matrix());
    } else {
      ws.dZ = ws.dA;
    }
    const MatrixXd& prev = k == 0 ? X : ws.A[k];
    g->dW[k].noalias() = ws.dZ * prev.transpose();
    g->db[k] = ws.dZ.rowwise().sum();
    if (k > 0) ws.dA.noalias() = p.W[k].transpose() * ws.dZ;
  }
  return loss;
}

}  // namespace

bool optimizerFromName(const std::string& name, Optimizer& out) {
  if (name == "gd" || name == "gradient_descent") {
    out = Optimizer::GradientDescent;
    return true;
  }
  if (name == "adam") {
    out = Optimizer::Adam;
    return true;
  }
  return false;
}

const char* optimizerName(Optimizer o) { return o == Optimizer::Adam ? "adam" : "gd"; }

TrainOptions readTrainOptions(const config::YamlNode& node) {
  TrainOptions o;
  if (node.has("optimizer")) {
    const config::YamlNode c = node.child("optimizer");
    std::string name;
    try {
      if (!c.node().IsScalar()) c.fail("is not a name (gd or adam)");
      name = c.node().as<std::string>();
    } catch (const YAML::Exception&) {
      c.fail("is not a name (gd or adam)");
    }
    if (!optimizerFromName(name, o.optimizer)) {
      c.fail(fmt::format("unknown optimizer '{}' (gd or adam)", name));
    }
  }
  auto integer = [&](const char* key, double lo, double hi) {
    const double v = node.number(key, lo, hi);
    if (v != std::floor(v)) node.child(key).fail(fmt::format("{} is not an integer", v));
    return v;
  };
  if (node.has("learning_rate")) o.learningRate = node.number("learning_rate", 1e-12, 1e3);
  if (node.has("iterations")) o.iterations = static_cast<int>(integer("iterations", 0, 1e9));
  if (node.has("seed")) o.seed = static_cast<std::uint64_t>(integer("seed", 0, 9.0e15));
  if (node.has("record_every")) o.recordEvery = static_cast<int>(integer("record_every", 1, 1e9));
  if (node.has("adam_beta1")) o.adamBeta1 = node.number("adam_beta1", 0.0, 0.999999);
  if (node.has("adam_beta2")) o.adamBeta2 = node.number("adam_beta2", 0.0, 0.999999999);
  if (node.has("adam_epsilon")) o.adamEpsilon = node.number("adam_epsilon", 1e-300, 1.0);
  return o;
}

double lossAndGradient(const Mlp& net, const MatrixXd& inputs, const MatrixXd& targets,
                       Gradient* grad) {
  checkShapes(net, inputs, targets);
  const Params p = paramsOf(net);
  const MatrixXd X = normalisedColumns(inputs, net.inputNormalisation());
  const MatrixXd Y = normalisedColumns(targets, net.outputNormalisation());
  if (grad != nullptr) *grad = zeroGradient(p);
  Workspace ws;
  return lossGrad(p, X, Y, grad, ws);
}

double mse(const Mlp& net, const MatrixXd& inputs, const MatrixXd& targets) {
  checkShapes(net, inputs, targets);
  double sum = 0.0;
  VectorXd in(net.inputSize());
  VectorXd out(net.outputSize());
  for (Eigen::Index i = 0; i < inputs.rows(); ++i) {
    in = inputs.row(i).transpose();
    net.evaluate(in, out);
    sum += (out - targets.row(i).transpose()).squaredNorm();
  }
  return sum / static_cast<double>(inputs.rows() * targets.cols());
}

TrainResult train(Mlp& net, const MatrixXd& inputs, const MatrixXd& targets,
                  const TrainOptions& o) {
  checkShapes(net, inputs, targets);
  if (o.iterations < 0 || o.recordEvery < 1 || o.progressEvery < 1 || !(o.learningRate > 0.0) ||
      !std::isfinite(o.learningRate)) {
    throw std::invalid_argument(
        "train: iterations ≥ 0, record/progress every ≥ 1 and a positive learning rate needed");
  }
  if (o.fitNormalisation) net.fitNormalisation(inputs, targets);
  if (o.initialise) net.initHe(o.seed);

  const MatrixXd X = normalisedColumns(inputs, net.inputNormalisation());
  const MatrixXd Y = normalisedColumns(targets, net.outputNormalisation());
  Params p = paramsOf(net);
  Gradient g = zeroGradient(p);
  Gradient m1 = zeroGradient(p);  // Adam's first and second moments
  Gradient m2 = zeroGradient(p);
  Workspace ws;
  double b1t = 1.0;
  double b2t = 1.0;

  TrainResult result;
  Params best = p;
  double bestLoss = std::numeric_limits<double>::infinity();
  for (int it = 0;; ++it) {
    const bool last = it == o.iterations;
    const double loss = lossGrad(p, X, Y, last ? nullptr : &g, ws);
    if (it == 0) result.initialLoss = loss;
    if (it % o.recordEvery == 0 || last) result.curve.push_back({it, loss});
    if (o.progress && (it % o.progressEvery == 0 || last)) o.progress(it, loss);
    // Adam's loss spikes now and then; the weights kept are those of the lowest loss seen.
    if (o.keepBest && loss < bestLoss) {
      bestLoss = loss;
      best = p;
      result.bestIteration = it;
    }
    if (last) {
      result.finalLoss = loss;
      break;
    }
    if (o.optimizer == Optimizer::GradientDescent) {
      for (std::size_t l = 0; l < p.W.size(); ++l) {  // eq. (4): x := x − η ∂E/∂x
        p.W[l] -= o.learningRate * g.dW[l];
        p.b[l] -= o.learningRate * g.db[l];
      }
    } else {
      b1t *= o.adamBeta1;
      b2t *= o.adamBeta2;
      const double lr = o.learningRate * std::sqrt(1.0 - b2t) / (1.0 - b1t);
      auto step = [&](auto& x, const auto& dx, auto& m, auto& v) {
        m = o.adamBeta1 * m + (1.0 - o.adamBeta1) * dx;
        v = o.adamBeta2 * v + (1.0 - o.adamBeta2) * dx.cwiseAbs2();
        x.array() -= lr * m.array() / (v.array().sqrt() + o.adamEpsilon);
      };
      for (std::size_t l = 0; l < p.W.size(); ++l) {
        step(p.W[l], g.dW[l], m1.dW[l], m2.dW[l]);
        step(p.b[l], g.db[l], m1.db[l], m2.db[l]);
      }
    }
  }
  if (o.keepBest) {
    result.bestLoss = bestLoss;
    storeParams(best, net);
  } else {
    result.bestLoss = result.finalLoss;
    result.bestIteration = o.iterations;
    storeParams(p, net);
  }
  return result;
}

}  // namespace naokick::dms

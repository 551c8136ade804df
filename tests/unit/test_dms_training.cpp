// Training the DMS network: full-batch gradient descent (the paper's eq. (4)) and Adam on a
// smooth pixel → ground map, the loss curve, the progress callback, and the training options.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "naokick/config/config_error.hpp"
#include "naokick/dms/training.hpp"
#include "test_dms_data.hpp"

namespace naokick::dms {
namespace {

class DmsTraining : public ::testing::Test {
 protected:
  void SetUp() override {
    test::makeSet(425, 1, trainIn, trainOut);  // the paper's 425 training pairs
    test::makeSet(20, 2, testIn, testOut);     // and 20 test pairs
  }
  Eigen::MatrixXd trainIn, trainOut, testIn, testOut;
};

TEST_F(DmsTraining, AdamReducesTheLossHundredfold) {
  Mlp net;
  TrainOptions o;
  o.optimizer = Optimizer::Adam;
  o.learningRate = 0.01;
  o.iterations = 10000;
  o.seed = 1;
  const TrainResult r = train(net, trainIn, trainOut, o);
  EXPECT_LT(r.finalLoss, r.initialLoss / 100.0) << r.initialLoss << " → " << r.finalLoss;
  // held-out pairs: the map generalises (errors of a few mm over a ~1 m field)
  const double testMse = mse(net, testIn, testOut);
  EXPECT_LT(std::sqrt(testMse), 0.01) << "test RMS error " << std::sqrt(testMse) << " m";
}

TEST_F(DmsTraining, GradientDescentReducesTheLoss) {
  Mlp net;
  TrainOptions o;
  o.optimizer = Optimizer::GradientDescent;
  o.learningRate = 0.05;
  o.iterations = 3000;
  const TrainResult r = train(net, trainIn, trainOut, o);
  EXPECT_LT(r.finalLoss, r.initialLoss / 100.0) << r.initialLoss << " → " << r.finalLoss;
}

TEST_F(DmsTraining, HeadAngleNetworkTrains) {
  // beyond the paper: 4 inputs (pixel u, v, head yaw, pitch); here the angles are irrelevant
  Eigen::MatrixXd in(trainIn.rows(), 4);
  in.leftCols(2) = trainIn;
  in.col(2).setLinSpaced(-0.5, 0.5);
  in.col(3).setConstant(0.4);  // constant: its std is stored as 1
  Mlp net({4, 8, 8, 2});
  TrainOptions o;
  o.optimizer = Optimizer::Adam;
  o.iterations = 1500;
  const TrainResult r = train(net, in, trainOut, o);
  EXPECT_LT(r.finalLoss, r.initialLoss / 30.0);
  EXPECT_EQ(net.inputNormalisation().std[3], 1.0);
}

TEST_F(DmsTraining, CurveProgressAndDeterminism) {
  Mlp a;
  Mlp b;
  TrainOptions o;
  o.iterations = 250;
  o.recordEvery = 100;
  o.progressEvery = 50;
  std::vector<int> seen;
  o.progress = [&](int it, double loss) {
    seen.push_back(it);
    EXPECT_TRUE(std::isfinite(loss));
  };
  const TrainResult ra = train(a, trainIn, trainOut, o);
  o.progress = nullptr;
  const TrainResult rb = train(b, trainIn, trainOut, o);
  EXPECT_EQ(seen, (std::vector<int>{0, 50, 100, 150, 200, 250}));
  ASSERT_EQ(ra.curve.size(), 4U);  // 0, 100, 200 and the last, 250
  EXPECT_EQ(ra.curve[0].iteration, 0);
  EXPECT_EQ(ra.curve[3].iteration, 250);
  EXPECT_DOUBLE_EQ(ra.curve[0].loss, ra.initialLoss);
  EXPECT_DOUBLE_EQ(ra.curve[3].loss, ra.finalLoss);
  EXPECT_EQ(ra.finalLoss, rb.finalLoss);  // a fixed seed: bit-identical
  for (int l = 0; l < a.layerCount(); ++l) EXPECT_EQ(a.weights(l), b.weights(l));
  // the reported loss is the one lossAndGradient computes for the final weights
  EXPECT_NEAR(lossAndGradient(a, trainIn, trainOut, nullptr), ra.finalLoss, 1e-12);
}

TEST_F(DmsTraining, ContinueWithoutReinitialising) {
  Mlp net;
  TrainOptions o;
  o.optimizer = Optimizer::Adam;
  o.iterations = 300;
  const TrainResult first = train(net, trainIn, trainOut, o);
  o.initialise = false;
  o.fitNormalisation = false;
  const TrainResult second = train(net, trainIn, trainOut, o);
  EXPECT_DOUBLE_EQ(second.initialLoss, first.finalLoss);
  EXPECT_LT(second.finalLoss, first.finalLoss);
}

TEST_F(DmsTraining, RejectsBadInput) {
  Mlp net;
  TrainOptions o;
  o.iterations = 1;
  EXPECT_THROW(train(net, trainIn.leftCols(1), trainOut, o), std::invalid_argument);
  EXPECT_THROW(train(net, trainIn.topRows(3), trainOut, o), std::invalid_argument);
  EXPECT_THROW(train(net, Eigen::MatrixXd(0, 2), Eigen::MatrixXd(0, 2), o), std::invalid_argument);
  o.learningRate = 0.0;
  EXPECT_THROW(train(net, trainIn, trainOut, o), std::invalid_argument);
}

std::filesystem::path writeTemp(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / name;
  std::ofstream(p) << text;
  return p;
}

TEST(DmsTrainOptions, ReadsASection) {
  const auto p = writeTemp("naokick_dms_train_ok.yaml",
                           "training:\n  optimizer: adam\n  learning_rate: 0.002\n"
                           "  iterations: 100000\n  seed: 42\n  record_every: 10\n");
  const TrainOptions o = readTrainOptions(config::YamlNode::load(p).child("training"));
  EXPECT_EQ(o.optimizer, Optimizer::Adam);
  EXPECT_DOUBLE_EQ(o.learningRate, 0.002);
  EXPECT_EQ(o.iterations, 100000);
  EXPECT_EQ(o.seed, 42U);
  EXPECT_EQ(o.recordEvery, 10);
  std::filesystem::remove(p);
}

TEST(DmsTrainOptions, ErrorsNameTheKey) {
  auto expectError = [](const std::string& body, const std::string& key) {
    const auto p = writeTemp("naokick_dms_train_bad.yaml", "training:\n" + body);
    try {
      readTrainOptions(config::YamlNode::load(p).child("training"));
      ADD_FAILURE() << "no error for " << body;
    } catch (const config::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("naokick_dms_train_bad.yaml"), std::string::npos);
    }
    std::filesystem::remove(p);
  };
  expectError("  optimizer: sgd\n", "training.optimizer");
  expectError("  iterations: 2.5\n", "training.iterations");
  expectError("  learning_rate: fast\n", "training.learning_rate");
  expectError("  record_every: 0\n", "training.record_every");
}

}  // namespace
}  // namespace naokick::dms

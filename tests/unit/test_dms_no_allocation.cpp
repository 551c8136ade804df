// Proves Mlp::infer / evaluate allocate nothing: global operator new is counted while the
// network runs. Its own executable because it replaces the global operator new.

#include <gtest/gtest.h>

#include <optional>

#include "allocation_counter.hpp"
#include "naokick/dms/mlp.hpp"
#include "naokick/dms/training.hpp"
#include "naokick/vision/dms_placer.hpp"
#include "test_dms_data.hpp"

namespace naokick::dms {
namespace {

TEST(DmsNoAllocation, TheCounterSeesAllocations) {
  std::uint64_t seen = 0;
  {
    const naokick::test::CountAllocations counting;
    auto* p = new int(3);
    seen = counting.count();
    delete p;
  }
  EXPECT_EQ(seen, 1U) << "the counting operator new is in effect";
}

Mlp trained(const std::vector<int>& sizes) {
  Eigen::MatrixXd in;
  Eigen::MatrixXd out;
  test::makeSet(50, 3, in, out);
  Eigen::MatrixXd x(in.rows(), sizes.front());
  x.setConstant(0.1);
  x.leftCols(2) = in;
  Mlp net(sizes);
  TrainOptions o;
  o.iterations = 20;
  train(net, x, out, o);
  return net;
}

TEST(DmsNoAllocation, InferAndEvaluate) {
  const Mlp paper = trained(Mlp::paperSizes());
  const Mlp wide = trained({4, kMaxWidth, kMaxWidth, kMaxWidth, 2});
  Eigen::Vector2d px(100.0, 200.0);
  Eigen::Vector4d pxHead(100.0, 200.0, 0.1, 0.4);
  Eigen::VectorXd dyn = Eigen::VectorXd::Constant(2, 300.0);  // allocated before counting
  Eigen::VectorXd out = Eigen::VectorXd::Zero(2);
  double sink = 0.0;

  std::optional<naokick::test::CountAllocations> counting;  // stops counting on any early return
  counting.emplace();
  for (int k = 0; k < 1000; ++k) {
    px.x() = k * 0.64;
    sink += paper.infer(px).sum();
    sink += wide.infer(pxHead).sum();
    sink += paper.infer(dyn).sum();
    paper.evaluate(px, out);
    sink += out.sum();
    sink += paper.infer(pxHead).sum();  // wrong size: NaN, still no allocation
  }
  const std::uint64_t allocations = counting->count();
  counting.reset();
  EXPECT_EQ(allocations, 0U);
  EXPECT_TRUE(std::isnan(sink));  // the wrong-size calls were NaN
}

// The robot's DMS as shipped (config/dms.yaml and its weights): choosing the network for the
// camera and head pose and placing a pixel allocates nothing either.
TEST(DmsNoAllocation, PlacerWithTheShippedNetworks) {
  const vision::DmsPlacer placer(
      vision::loadDmsConfig(std::filesystem::path(NAOKICK_CONFIG_DIR) / "dms.yaml"));
  double sink = 0.0;
  int placed = 0;
  std::optional<naokick::test::CountAllocations> counting;
  counting.emplace();
  for (int k = 0; k < 1000; ++k) {
    const vision::Pixel px{100.0 + k * 0.4, 300.0 + k * 0.1};
    const double yaw = (k % 3 == 0) ? 0.0 : 0.1;  // fixed-pose and head-pose networks
    const auto b =
        placer.place(vision::DmsObject::Ball, vision::Camera::Bottom, px, yaw, 0.4363323);
    const auto t = placer.place(vision::DmsObject::Target, vision::Camera::Top, px, 0.0, 0.4363323);
    placed += (b.placed ? 1 : 0) + (t.placed ? 1 : 0);
    sink += b.groundR.sum() + t.groundR.sum();
  }
  const std::uint64_t allocations = counting->count();
  counting.reset();
  EXPECT_EQ(allocations, 0U);
  EXPECT_EQ(placed, 2000);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace naokick::dms

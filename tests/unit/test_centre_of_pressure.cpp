// A foot's centre of pressure from its four FSRs (nao_v6.yaml fsr), and the rectangle inside
// them where a measured CoP can lie.

#include <gtest/gtest.h>

#include "motion_fixture.hpp"
#include "naokick/model/centre_of_pressure.hpp"

namespace naokick::model {
namespace {

const FsrLayout& layout() { return test::realRobot().model.fsr; }

TEST(CentreOfPressure, OneLoadedSensorIsItsPositionAndTheRightFootIsTheMirror) {
  // Left foot, FrontLeft only: its outer front corner (B-Human's 70.25, 29.9 mm).
  const auto fl = centreOfPressure(layout(), Side::Left, {2.0F, 0.0F, 0.0F, 0.0F}, 1.0);
  ASSERT_TRUE(fl);
  EXPECT_NEAR(fl->x(), 0.07025, 1e-9);
  EXPECT_NEAR(fl->y(), 0.0299, 1e-9);
  // Right foot, FrontLeft: its INNER front corner, the mirror of the left foot's FrontRight.
  const auto rfl = centreOfPressure(layout(), Side::Right, {2.0F, 0.0F, 0.0F, 0.0F}, 1.0);
  ASSERT_TRUE(rfl);
  EXPECT_NEAR(rfl->y(), 0.0231, 1e-9);
  const auto rrr = centreOfPressure(layout(), Side::Right, {0.0F, 0.0F, 0.0F, 2.0F}, 1.0);
  ASSERT_TRUE(rrr);
  EXPECT_NEAR(rrr->x(), -0.03025, 1e-9);
  EXPECT_NEAR(rrr->y(), -0.0299, 1e-9);
}

TEST(CentreOfPressure, EvenLoadIsTheSensorsMeanAndTooLittleLoadIsNone) {
  const auto even = centreOfPressure(layout(), Side::Left, {1.0F, 1.0F, 1.0F, 1.0F}, 1.0);
  ASSERT_TRUE(even);
  EXPECT_NEAR(even->x(), (0.07025 * 2 - 0.03025 - 0.02965) / 4.0, 1e-9);
  EXPECT_NEAR(even->y(), (0.0299 * 2 - 0.0231 - 0.0191) / 4.0, 1e-9);
  EXPECT_FALSE(centreOfPressure(layout(), Side::Left, {0.2F, 0.2F, 0.2F, 0.2F}, 1.0));
  EXPECT_FALSE(centreOfPressure(layout(), Side::Left, {0.0F, 0.0F, 0.0F, 0.0F}, 0.0));
  // A dead sensor reading negative or NaN counts as nothing, not as a pull.
  const auto odd = centreOfPressure(layout(), Side::Left, {2.0F, -5.0F, NAN, 0.0F}, 1.0);
  ASSERT_TRUE(odd);
  EXPECT_NEAR(odd->x(), 0.07025, 1e-9);
}

TEST(CentreOfPressure, APointOutsideTheSensorsIsMovedOntoTheirRectangle) {
  const Eigen::Vector2d centre(0.02, 0.005);
  EXPECT_EQ(clampToFsrRectangle(layout(), Side::Left, centre), centre);
  // A ZMP at the toes (sole front 114 mm) reads as on the front sensors' line, 70.25 mm.
  EXPECT_NEAR(clampToFsrRectangle(layout(), Side::Left, {0.10, 0.0}).x(), 0.07025, 1e-12);
  // The heel: the rear sensors' foremost, RR at −29.65 mm; the left foot's inner side (−y).
  const Eigen::Vector2d heel = clampToFsrRectangle(layout(), Side::Left, {-0.04, -0.03});
  EXPECT_NEAR(heel.x(), -0.02965, 1e-12);
  EXPECT_NEAR(heel.y(), -0.0191, 1e-12);
  // The right foot's outer side is −y: its FR and RR, the mirror of the left's FL and RL.
  EXPECT_NEAR(clampToFsrRectangle(layout(), Side::Right, {0.02, -0.05}).y(), -0.0299, 1e-12);
  EXPECT_NEAR(clampToFsrRectangle(layout(), Side::Right, {0.02, 0.05}).y(), 0.0191, 1e-12);
}

TEST(CentreOfPressure, EachFootsReadingsOutOfLolasEight) {
  const std::array<float, 8> all{1, 2, 3, 4, 5, 6, 7, 8};
  EXPECT_EQ(footFsrKg(all, Side::Left), (std::array<float, 4>{1, 2, 3, 4}));
  EXPECT_EQ(footFsrKg(all, Side::Right), (std::array<float, 4>{5, 6, 7, 8}));
}

}  // namespace
}  // namespace naokick::model

#pragma once
// The front contour of the foot, x = f(y), fitted by least squares to measured points (the
// paper's (8) and Fig. 5): part of the robot's body. The points are in nao_v6.yaml (`foot:`);
// where the contour meets a ball is the kick planner's (kick/foot_contact.hpp).
//
// Frames: the contour is kept in the RIGHT foot's sole frame (origin on the sole straight below
// the ankle, x forward, y left, z up); the left foot is its mirror image (y → −y). The paper
// writes (8) in {R} for the standing right foot, whose sole origin is at y = −0.05 m in {R}:
// x_sole = f(y_R), y_sole = y_R + 0.05.
//
// Sign convention: for x = f(y) the outward normal is (1, −f′(y)) normalised, so a flat,
// unyawed foot meets a kick along K = (cos θ, sin θ, 0) where f′(y) = −tan θ. The paper writes
// f′(y) = tan θ; taken literally that lands on the outer side of the foot (design.md).
//
// Fitting is not real-time safe (it allocates); evaluating is.

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

#include "naokick/model/side.hpp"

namespace naokick::model {

/// x = Σ a_k·u^k with u = (y − centreM)/halfWidthM, y in the right sole frame. Scaling y to
/// u ∈ [−1, 1] over the points keeps the least-squares system well conditioned (y^4 of a few
/// centimetres is ~1e−6).
struct FootContour {
  Eigen::VectorXd coefficientsInU;  // a_0 … a_degree
  double centreM = 0.0;
  double halfWidthM = 1.0;
  double yMinM = 0.0;  // the fitted range of y, right sole frame
  double yMaxM = 0.0;
  int degree() const { return static_cast<int>(coefficientsInU.size()) - 1; }
};

enum class FitReason { Ok, BadDegree, TooFewPoints, NotFinite, RankDeficient };
std::string_view reasonName(FitReason r);

struct [[nodiscard]] FootContourFit {
  FootContour contour;
  FitReason reason = FitReason::NotFinite;
  std::string message;
  double rmsResidualM = 0.0;  // of x over the points
  double maxResidualM = 0.0;
  [[nodiscard]] bool ok() const { return reason == FitReason::Ok; }
};

/// Least-squares polynomial x = f(y) of `degree` (1…8) through `pointsInRightSoleM`, each
/// (x, y) in the right sole frame. Needs at least degree + 1 points with distinct y.
[[nodiscard]] FootContourFit fitFootContour(const std::vector<Eigen::Vector2d>& pointsInRightSoleM,
                                            int degree);

/// The range of y in the sole frame of `foot` (mirrored for the left foot).
struct YRangeM {
  double minM = 0.0;
  double maxM = 0.0;
};
YRangeM contourRange(const FootContour& contour, Side foot);

/// One point of the contour of `foot` in that foot's sole frame.
struct ContourSample {
  double ySoleM = 0.0;
  double xSoleM = 0.0;                                      // f(y)
  double slope = 0.0;                                       // f′(y) = dx/dy
  Eigen::Vector3d normalInSole = Eigen::Vector3d::UnitX();  // (1, −f′(y), 0) normalised
};

/// f, f′ and the outward normal of the contour of `foot` at y (sole frame of that foot; the
/// left foot's contour is f_left(y) = f_right(−y)). Real-time safe.
ContourSample evaluateContour(const FootContour& contour, Side foot, double ySoleM);

/// Power-basis coefficients c_0 … c_n of the right foot's contour in a frame whose y is
/// y′ = y_sole + soleOriginYM (the frame's y of the right sole origin): x = Σ c_k·y′^k.
/// soleOriginYM = 0 gives the sole frame; −0.05 gives {R} of the standing robot, i.e. the
/// paper's (8).
Eigen::VectorXd powerCoefficients(const FootContour& contour, double soleOriginYM);

}  // namespace naokick::model

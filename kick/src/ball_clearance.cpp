#include "naokick/kick/ball_clearance.hpp"

#include <algorithm>
#include <cmath>

#include "naokick/kick/foot_contact.hpp"
#include "naokick/kick/sole_clearance.hpp"

namespace naokick::kick {

namespace {

namespace kin = model;

/// Depth of a disc of radius r at p (right sole frame) into the right foot's outline.
double depthInRightFoot(const kin::FootContour& contour, const kin::SoleOutline& sole,
                        const Eigen::Vector2d& p, double r) {
  const auto front = [&](double y) {
    const double clamped = std::clamp(y, contour.yMinM, contour.yMaxM);
    return evaluateContour(contour, Side::Right, clamped).xSoleM;
  };
  const double yOuter = -sole.outerM;  // the right foot's outer side is −y
  const double yInner = sole.innerM;
  // The outline's boundary: the back edge, the two sides and the front curve (sampled).
  constexpr int kSamples = 64;
  Eigen::Vector2d previous(front(yOuter), yOuter);
  double d = pointSegmentDistance(p, {-sole.backM, yOuter}, {-sole.backM, yInner});
  d = std::min(d, pointSegmentDistance(p, {-sole.backM, yOuter}, previous));
  d = std::min(d, pointSegmentDistance(p, {-sole.backM, yInner}, {front(yInner), yInner}));
  for (int i = 1; i <= kSamples; ++i) {
    const double y = yOuter + (yInner - yOuter) * i / kSamples;
    const Eigen::Vector2d next(front(y), y);
    d = std::min(d, pointSegmentDistance(p, previous, next));
    previous = next;
  }
  const bool inside =
      p.y() >= yOuter && p.y() <= yInner && p.x() >= -sole.backM && p.x() <= front(p.y());
  return inside ? r + d : r - d;
}

}  // namespace

BallInFoot ballInStandingFeet(const KickConfig& config, const kin::RobotModel& model,
                              const Eigen::Vector2d& ballXyM) {
  const double half = model.stand.feetApartM / 2.0;
  // Each foot in the right foot's frame: the left one is its mirror image (y → −y).
  const Eigen::Vector2d inRight(ballXyM.x(), ballXyM.y() + half);
  const Eigen::Vector2d inLeftMirrored(ballXyM.x(), -(ballXyM.y() - half));
  const kin::FootContour& front = model.footFront.contour;
  const double right = depthInRightFoot(front, model.sole, inRight, config.ballRadiusM);
  const double left = depthInRightFoot(front, model.sole, inLeftMirrored, config.ballRadiusM);
  return right >= left ? BallInFoot{right, Side::Right} : BallInFoot{left, Side::Left};
}

}  // namespace naokick::kick

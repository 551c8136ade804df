#include "naokick/vision/perception.hpp"

namespace naokick::vision {

namespace {

PlacedPoint placed(const DmsPlacer& placer, DmsObject object, Camera camera, const Pixel& px,
                   double yaw, double pitch) {
  PlacedPoint p;
  p.seen = true;
  p.u = px.u;
  p.v = px.v;
  const DmsPlacement g = placer.place(object, camera, px, yaw, pitch);
  p.placed = g.placed;
  p.xM = g.groundR.x();
  p.yM = g.groundR.y();
  return p;
}

}  // namespace

Perception::Perception(const CameraConfig& cameras, const DmsPlacer& placer,
                       const GoalPostParams& posts)
    : ballDetector_(cameras.ballDetector, cameras.bottom), posts_(posts), placer_(placer) {}

PlacedPoint Perception::ball(const cv::Mat& bottomYuyv, double yaw, double pitch) const {
  const BallDetection d = ballDetector_.detect(bottomYuyv);
  // A ball cut by the image border has a biased centre: seen, but not placed.
  if (!d.found) return {};
  if (d.touchesBorder) {
    PlacedPoint p;
    p.seen = true;
    p.u = d.centre.u;
    p.v = d.centre.v;
    return p;
  }
  return placed(placer_, DmsObject::Ball, Camera::Bottom, d.centre, yaw, pitch);
}

void Perception::goalPosts(const cv::Mat& topYuyv, double yaw, double pitch, PlacedPoint& left,
                           PlacedPoint& right) const {
  left = {};
  right = {};
  const std::vector<GoalPostDetection> posts = detectGoalPosts(topYuyv, posts_);
  if (posts.empty()) return;
  left = placed(placer_, DmsObject::Target, Camera::Top, posts.front().base, yaw, pitch);
  if (posts.size() >= 2) {
    right = placed(placer_, DmsObject::Target, Camera::Top, posts.back().base, yaw, pitch);
  }
}

}  // namespace naokick::vision

#pragma once
// One vision step: a bottom camera frame → the ball, a top camera frame → the goal posts, each
// detection placed on the ground by the DMS at the head pose it was seen with. Runs in the
// vision thread (OpenCV allocates), never in the motion tick.

#include <opencv2/core.hpp>

#include "naokick/vision/ball_detector.hpp"
#include "naokick/vision/dms_placer.hpp"
#include "naokick/vision/goal_post_detector.hpp"
#include "naokick/vision/percept.hpp"

namespace naokick::vision {

class Perception {
 public:
  Perception(const CameraConfig& cameras, const DmsPlacer& placer,
             const GoalPostParams& posts = {});

  /// The ball in a bottom camera YUYV frame, placed with the ball network.
  PlacedPoint ball(const cv::Mat& bottomYuyv, double headYawRad, double headPitchRad) const;
  /// The two outermost goal posts in a top camera YUYV frame, placed with the target network;
  /// fewer than two posts leaves `right` (and, with none, `left`) unseen.
  void goalPosts(const cv::Mat& topYuyv, double headYawRad, double headPitchRad, PlacedPoint& left,
                 PlacedPoint& right) const;

 private:
  BallDetector ballDetector_;
  GoalPostParams posts_;
  const DmsPlacer& placer_;
};

}  // namespace naokick::vision

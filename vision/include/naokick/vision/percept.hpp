#pragma once
// What vision tells the motion loop about one moment: the ball and the goal posts, placed on
// the ground in {R} by the DMS. Plain numbers only, so it crosses threads through a
// LatestMailbox (trivially copyable).

#include <cstdint>

namespace naokick::vision {

struct PlacedPoint {
  bool seen = false;    // detected in the image
  bool placed = false;  // and placed by a DMS network that serves this camera and head pose
  double u = 0.0;       // the detection, px (OpenCV column, row)
  double v = 0.0;
  double xM = 0.0;  // the ground point in {R}, m
  double yM = 0.0;
};

struct Percept {
  std::uint64_t sequence = 0;  // frames processed so far
  std::int64_t stampNs = 0;    // steady clock of the frame's processing
  double headYawRad = 0.0;     // the head pose the DMS used
  double headPitchRad = 0.0;
  PlacedPoint ball;      // bottom camera
  PlacedPoint leftPost;  // top camera; left and right in the image (left is +y in {R})
  PlacedPoint rightPost;
  bool hasTopFrame = false;  // a top camera frame went into this percept
};

}  // namespace naokick::vision

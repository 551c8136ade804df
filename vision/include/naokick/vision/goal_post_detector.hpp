#pragma once
// White goal-post bases on a YUYV 4:2:2 frame: columns holding a long vertical white run that
// stands on green (below) and does not continue into green (above, unlike a field line); adjacent
// such columns form one post; its base is the lowest white pixel of the post above any field
// line it stands behind, at the middle of the columns reaching down there. Not real-time
// safe (OpenCV allocates).

#include <opencv2/core.hpp>
#include <vector>

#include "naokick/vision/projection.hpp"

namespace naokick::vision {

struct GoalPostParams {
  int whiteSaturationMax = 60;  // OpenCV HSV
  int whiteValueMin = 170;
  int greenHueMin = 35;
  int greenHueMax = 90;
  int greenSaturationMin = 80;
  int minRunPx = 20;       // vertical white run of a post column
  int minWidthPx = 3;      // columns per post
  int maxColumnGapPx = 2;  // columns that may fail inside one post
};

struct GoalPostDetection {
  Pixel base;  // the post's lowest white pixel above a line, u the middle of the columns there
  int leftColumn = 0;
  int rightColumn = 0;
  int topRow = 0;  // the highest row of the post's runs
};

/// The posts found, left to right in the image. An empty vector is an answer, not an error.
std::vector<GoalPostDetection> detectGoalPosts(const cv::Mat& yuyv,
                                               const GoalPostParams& params = {});

}  // namespace naokick::vision

#include "naokick/vision/goal_post_detector.hpp"

#include <algorithm>
#include <opencv2/imgproc.hpp>

namespace naokick::vision {

namespace {

struct ColumnHit {
  bool ok = false;
  int bottom = 0;  // lowest white row of the qualifying run
  int top = 0;
};

}  // namespace

std::vector<GoalPostDetection> detectGoalPosts(const cv::Mat& yuyv, const GoalPostParams& p) {
  CV_Assert(yuyv.type() == CV_8UC2);
  cv::Mat bgr, hsv, white, green;
  cv::cvtColor(yuyv, bgr, cv::COLOR_YUV2BGR_YUYV);
  cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
  cv::inRange(hsv, cv::Scalar(0, 0, p.whiteValueMin), cv::Scalar(180, p.whiteSaturationMax, 255),
              white);
  cv::inRange(hsv, cv::Scalar(p.greenHueMin, p.greenSaturationMin, 30),
              cv::Scalar(p.greenHueMax, 255, 255), green);
  const int rows = white.rows;
  const int cols = white.cols;
  auto greenNear = [&](int col, int fromRow, int step) {  // ≥ 2 of the 3 rows from fromRow
    int n = 0;
    for (int k = 0; k < 3; ++k) {
      const int r = fromRow + step * k;
      if (r >= 0 && r < rows && green.at<uchar>(r, col)) ++n;
    }
    return n >= 2;
  };
  std::vector<ColumnHit> hits(static_cast<std::size_t>(cols));
  for (int c = 0; c < cols; ++c) {
    int r = rows - 1;
    while (r >= 0) {
      while (r >= 0 && !white.at<uchar>(r, c)) --r;
      if (r < 0) break;
      const int bottom = r;
      int gap = 0;
      int top = r;
      while (r >= 0 && gap <= 2) {  // the run upward, tolerating 2-px gaps of noise
        if (white.at<uchar>(r, c)) {
          top = r;
          gap = 0;
        } else {
          ++gap;
        }
        --r;
      }
      const bool standsOnGreen = bottom + 1 < rows && greenNear(c, bottom + 1, 1);
      const bool greenAbove = top > 0 && greenNear(c, top - 1, -1);
      if (bottom - top + 1 >= p.minRunPx && standsOnGreen && !greenAbove) {
        hits[static_cast<std::size_t>(c)] = {true, bottom, top};
        break;
      }
      r = top - 1;
    }
  }
  std::vector<GoalPostDetection> posts;
  int c = 0;
  while (c < cols) {
    if (!hits[static_cast<std::size_t>(c)].ok) {
      ++c;
      continue;
    }
    const int first = c;
    int last = c;
    int bottom = hits[static_cast<std::size_t>(c)].bottom;
    int top = hits[static_cast<std::size_t>(c)].top;
    int next = c + 1;
    while (next < cols && next - last <= p.maxColumnGapPx + 1) {
      const ColumnHit& h = hits[static_cast<std::size_t>(next)];
      if (h.ok) {
        last = next;
        bottom = std::max(bottom, h.bottom);
        top = std::min(top, h.top);
      }
      ++next;
    }
    if (last - first + 1 >= p.minWidthPx) {
      GoalPostDetection d;
      d.base = {(first + last) / 2.0, static_cast<double>(bottom)};
      d.leftColumn = first;
      d.rightColumn = last;
      d.topRow = top;
      posts.push_back(d);
    }
    c = last + 1;
  }
  return posts;
}

}  // namespace naokick::vision

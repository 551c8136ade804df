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

/// The post's base: its lowest white pixel above any field line it stands behind or on, at the
/// middle of the columns that reach down to it. Not the middle of all the post's columns: a
/// post away from the image centre leans in the image, and its upper columns pull that middle
/// towards the lean (5–10 px for a pole 1.7 m ahead and 0.55 m to the side).
Pixel postBase(const cv::Mat& white, std::vector<ColumnHit>& hits, int first, int last, int bottom,
               int top) {
  const int cols = white.cols;
  // A field line in front of (or under) the post joins its white run from below; its rows are
  // white beside the post too. The base is above them.
  const int margin = std::max(3, (last - first + 1) / 2);
  const auto whiteBeside = [&](int r) {
    const int l = first - margin, rr = last + margin;
    return (l >= 0 && white.at<uchar>(r, l)) || (rr < cols && white.at<uchar>(r, rr));
  };
  int limit = bottom;
  while (limit > top && whiteBeside(limit)) --limit;
  int lowest = -1;
  for (int c = first; c <= last; ++c) {
    ColumnHit& h = hits[static_cast<std::size_t>(c)];
    if (!h.ok) continue;
    if (h.bottom > limit) {  // the column's run began in the line: its lowest white above it
      int r = limit;
      while (r >= h.top && !white.at<uchar>(r, c)) --r;
      h.bottom = r >= h.top ? r : -1;
    }
    lowest = std::max(lowest, h.bottom);
  }
  if (lowest < 0) return {(first + last) / 2.0, static_cast<double>(bottom)};
  // The columns whose run ends within this many rows of the lowest: the front of the base.
  constexpr int kBaseRows = 2;
  double sum = 0.0;
  int n = 0;
  for (int c = first; c <= last; ++c) {
    const ColumnHit& h = hits[static_cast<std::size_t>(c)];
    if (h.ok && h.bottom >= 0 && h.bottom >= lowest - kBaseRows) {
      sum += c;
      ++n;
    }
  }
  return {sum / n, static_cast<double>(lowest)};
}

/// Whether at least 2 of the 3 rows from `fromRow` (going by `step`) are green at column `col`.
bool greenNear(const cv::Mat& green, int col, int fromRow, int step) {
  int n = 0;
  for (int k = 0; k < 3; ++k) {
    const int r = fromRow + step * k;
    if (r >= 0 && r < green.rows && green.at<uchar>(r, col)) ++n;
  }
  return n >= 2;
}

/// The lowest white run of column c, long enough, that stands on green with no green above: a
/// post's column. Not ok if the column has none.
ColumnHit columnHit(const cv::Mat& white, const cv::Mat& green, int c, int minRunPx) {
  const int rows = white.rows;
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
    const bool standsOnGreen = bottom + 1 < rows && greenNear(green, c, bottom + 1, 1);
    const bool greenAbove = top > 0 && greenNear(green, c, top - 1, -1);
    if (bottom - top + 1 >= minRunPx && standsOnGreen && !greenAbove) return {true, bottom, top};
    r = top - 1;
  }
  return {};
}

/// Neighbouring post columns joined into posts at least p.minWidthPx wide.
std::vector<GoalPostDetection> groupColumns(const cv::Mat& white, std::vector<ColumnHit>& hits,
                                            const GoalPostParams& p) {
  const int cols = white.cols;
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
    // Off the image centre a post leans: at its lower edge columns whose run ends at the edge
    // with green above are rightly refused, and leave a sliver of accepted ones beyond them.
    // A gap of up to a third of the post's width so far is still the same post.
    const auto gapAllowed = [&] { return std::max(p.maxColumnGapPx, (last - first + 1) / 3); };
    while (next < cols && next - last <= gapAllowed() + 1) {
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
      d.base = postBase(white, hits, first, last, bottom, top);
      d.leftColumn = first;
      d.rightColumn = last;
      d.topRow = top;
      posts.push_back(d);
    }
    c = last + 1;
  }
  return posts;
}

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
  std::vector<ColumnHit> hits(static_cast<std::size_t>(white.cols));
  for (int c = 0; c < white.cols; ++c)
    hits[static_cast<std::size_t>(c)] = columnHit(white, green, c, p.minRunPx);
  return groupColumns(white, hits, p);
}

}  // namespace naokick::vision

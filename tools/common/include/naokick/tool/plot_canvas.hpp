#pragma once
// The drawing helpers naokick-tool's OpenCV plots share: text in the plots' one font, dashed
// lines, a linear axis mapping with tick steps, and writing the PNG. Not real-time safe.

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace naokick::tool {

/// Text in FONT_HERSHEY_SIMPLEX, anti-aliased, at `at` (the baseline's left end).
void drawText(cv::Mat& img, const std::string& text, cv::Point at, double scale = 0.45,
              cv::Scalar colour = {60, 60, 60});

/// A dashed line: `dash` pixels drawn, `gap` left out, from a to b.
void drawDashedLine(cv::Mat& img, cv::Point a, cv::Point b, cv::Scalar colour, int thickness = 1,
                    int dash = 4, int gap = 4);

/// Writes the image as PNG; throws UsageError naming the path when it cannot.
void savePng(const cv::Mat& img, const std::string& path);

/// A linear map of the values lo … hi onto the pixels p0 … p1 (p1 < p0 for an upward axis).
struct LinearAxis {
  double lo = 0.0;
  double hi = 1.0;
  int p0 = 0;
  int p1 = 1;
  int operator()(double v) const;
  /// Tick values: multiples of a 1-2-5 step, about `count` of them inside lo … hi.
  std::vector<double> ticks(int count = 6) const;
};

}  // namespace naokick::tool

#include "naokick/tool/plot_canvas.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "naokick/tool/number_list.hpp"
#include "naokick/vision/image_io.hpp"

namespace naokick::tool {

void drawText(cv::Mat& img, const std::string& text, cv::Point at, double scale,
              cv::Scalar colour) {
  cv::putText(img, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, colour, 1, cv::LINE_AA);
}

void drawDashedLine(cv::Mat& img, cv::Point a, cv::Point b, cv::Scalar colour, int thickness,
                    int dash, int gap) {
  const cv::Point2d d(b - a);
  const double length = std::hypot(d.x, d.y);
  if (length < 1.0) return;
  const cv::Point2d u = d / length;
  for (double s = 0.0; s < length; s += dash + gap) {
    const double e = std::min(s + dash, length);
    cv::line(img, cv::Point2d(a) + u * s, cv::Point2d(a) + u * e, colour, thickness, cv::LINE_AA);
  }
}

void savePng(const cv::Mat& img, const std::string& path) {
  if (const std::string error = vision::writeImage(path, img); !error.empty()) {
    throw UsageError(fmt::format("cannot write plot '{}': {}", path, error));
  }
}

int LinearAxis::operator()(double v) const {
  const double span = hi - lo;
  const double f = span != 0.0 ? (v - lo) / span : 0.5;
  return p0 + static_cast<int>(std::lround(f * (p1 - p0)));
}

std::vector<double> LinearAxis::ticks(int count) const {
  std::vector<double> out;
  const double span = hi - lo;
  if (!(span > 0.0) || !std::isfinite(span) || count < 1) return out;
  const double raw = span / count;
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  double step = decade;
  for (const double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * decade;
    if (step >= raw) break;
  }
  for (double t = std::ceil(lo / step) * step; t <= hi + 1e-9 * span; t += step) {
    out.push_back(std::abs(t) < 1e-12 * step ? 0.0 : t);
  }
  return out;
}

}  // namespace naokick::tool

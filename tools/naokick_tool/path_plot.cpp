#include "path_plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "naokick/tool/number_list.hpp"
#include "naokick/vision/image_io.hpp"

namespace naokick::tool {
namespace {

constexpr int kWidth = 800;
constexpr int kHeight = 600;

/// Oblique view: x (forward) to the right and slightly up, y (left) into the page to the
/// upper left, z up. Returns pixel coordinates after the fit below.
struct View {
  Eigen::Vector3d lo, hi;
  double scale = 1.0;
  cv::Point2d offset;
  cv::Point2d raw(const Eigen::Vector3d& p) const {
    return {p.x() - 0.5 * p.y(), -(p.z() + 0.3 * p.y())};
  }
  cv::Point px(const Eigen::Vector3d& p) const {
    const cv::Point2d r = raw(p);
    return {static_cast<int>(std::lround(r.x * scale + offset.x)),
            static_cast<int>(std::lround(r.y * scale + offset.y))};
  }
};

}  // namespace

void writePathPlot(const kick::CubicSegments& s, const std::string& pngPath,
                   const std::string& title) {
  std::vector<Eigen::Vector3d> path;
  const int n = 200;
  for (int i = 0; i <= n; ++i) path.push_back(kick::positionAt(s, s.durationS() * i / n));
  View v;
  v.lo = v.hi = path.front();
  for (const auto& p : path) {
    v.lo = v.lo.cwiseMin(p);
    v.hi = v.hi.cwiseMax(p);
  }
  v.lo.z() = 0.0;  // show the ground
  // Fit the projected bounding box into the image with a margin.
  cv::Point2d a(1e9, 1e9), b(-1e9, -1e9);
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d c((i & 1) ? v.hi.x() : v.lo.x(), (i & 2) ? v.hi.y() : v.lo.y(),
                            (i & 4) ? v.hi.z() : v.lo.z());
    const cv::Point2d r = v.raw(c);
    a.x = std::min(a.x, r.x), a.y = std::min(a.y, r.y), b.x = std::max(b.x, r.x),
    b.y = std::max(b.y, r.y);
  }
  v.scale = std::min((kWidth - 160) / std::max(b.x - a.x, 1e-6),
                     (kHeight - 160) / std::max(b.y - a.y, 1e-6));
  v.offset = cv::Point2d(80 - a.x * v.scale, 100 - a.y * v.scale);

  cv::Mat img(kHeight, kWidth, CV_8UC3, cv::Scalar(255, 255, 255));
  // The bounding box on the ground and the axes, with their ranges in mm.
  const Eigen::Vector3d o(v.lo.x(), v.lo.y(), 0.0);
  const cv::Scalar grey(150, 150, 150);
  cv::line(img, v.px(o), v.px({v.hi.x(), v.lo.y(), 0.0}), grey, 1, cv::LINE_AA);
  cv::line(img, v.px(o), v.px({v.lo.x(), v.hi.y(), 0.0}), grey, 1, cv::LINE_AA);
  cv::line(img, v.px(o), v.px({v.lo.x(), v.lo.y(), v.hi.z()}), grey, 1, cv::LINE_AA);
  const auto label = [&](const Eigen::Vector3d& p, const std::string& t, cv::Point shift = {4, 4}) {
    cv::putText(img, t, v.px(p) + shift, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(60, 60, 60), 1,
                cv::LINE_AA);
  };
  label({v.hi.x(), v.lo.y(), 0.0},
        fmt::format("x {:.0f}..{:.0f} mm", v.lo.x() * 1e3, v.hi.x() * 1e3));
  label({v.lo.x(), v.hi.y(), 0.0},
        fmt::format("y {:.0f}..{:.0f} mm", v.lo.y() * 1e3, v.hi.y() * 1e3));
  label({v.lo.x(), v.lo.y(), v.hi.z()}, fmt::format("z 0..{:.0f} mm", v.hi.z() * 1e3), {-40, -12});
  // Drop lines to the ground every few samples, so the depth reads.
  for (int i = 0; i <= n; i += 20) {
    cv::line(img, v.px(path[i]), v.px({path[i].x(), path[i].y(), 0.0}), cv::Scalar(220, 220, 220),
             1, cv::LINE_AA);
  }
  // q1 dotted (blue), q2 solid (green).
  const int contact = static_cast<int>(std::lround(n * s.toContactS / s.durationS()));
  for (int i = 0; i < n; ++i) {
    if (i < contact) {
      if (i % 4 < 2)
        cv::line(img, v.px(path[i]), v.px(path[i + 1]), cv::Scalar(200, 80, 0), 2, cv::LINE_AA);
    } else {
      cv::line(img, v.px(path[i]), v.px(path[i + 1]), cv::Scalar(40, 160, 40), 2, cv::LINE_AA);
    }
  }
  cv::circle(img, v.px(path[contact]), 6, cv::Scalar(0, 0, 230), cv::FILLED, cv::LINE_AA);
  label(path[contact], "contact p_Rc,k = p_Bc");
  label(path.front(), "p_Rc,0", {8, 16});
  label(path.back(), "p_Rc,f");
  cv::putText(img, title, {20, 30}, cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(0, 0, 0), 1,
              cv::LINE_AA);
  cv::putText(img, "q1 (to contact) dotted, q2 (after contact) solid; {R}, oblique view", {20, 55},
              cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(60, 60, 60), 1, cv::LINE_AA);
  if (const std::string error = vision::writeImage(pngPath, img); !error.empty()) {
    throw UsageError(fmt::format("cannot write --plot file '{}': {}", pngPath, error));
  }
}

}  // namespace naokick::tool

#include "dms_plots.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "naokick/tool/plot_canvas.hpp"

namespace naokick::tool {
namespace {

constexpr int kWidth = 800;
constexpr int kHeight = 600;
constexpr int kLeft = 90;
constexpr int kRight = 30;
constexpr int kTop = 60;
constexpr int kBottom = 60;

const cv::Scalar kColours[] = {{200, 80, 0}, {40, 40, 220}, {40, 160, 40}, {120, 0, 160}};

}  // namespace

void writeLossPlot(const std::vector<LossSeries>& series, const std::string& pngPath,
                   const std::string& title) {
  double itMax = 1.0, lo = 1e300, hi = -1e300;
  for (const auto& s : series) {
    for (const auto& p : s.curve) {
      if (!(p.loss > 0.0) || !std::isfinite(p.loss)) continue;
      itMax = std::max(itMax, static_cast<double>(p.iteration));
      lo = std::min(lo, std::log10(p.loss));
      hi = std::max(hi, std::log10(p.loss));
    }
  }
  if (lo > hi) lo = -1.0, hi = 0.0;
  lo = std::floor(lo);
  hi = std::ceil(hi);
  if (hi <= lo) hi = lo + 1.0;
  cv::Mat img(kHeight, kWidth, CV_8UC3, cv::Scalar(255, 255, 255));
  const int w = kWidth - kLeft - kRight;
  const int h = kHeight - kTop - kBottom;
  auto px = [&](double it, double loss) {
    return cv::Point(kLeft + static_cast<int>(std::lround(w * it / itMax)),
                     kTop + static_cast<int>(std::lround(h * (hi - std::log10(loss)) / (hi - lo))));
  };
  for (double d = lo; d <= hi + 1e-9; d += 1.0) {
    const int y = kTop + static_cast<int>(std::lround(h * (hi - d) / (hi - lo)));
    cv::line(img, {kLeft, y}, {kLeft + w, y}, cv::Scalar(225, 225, 225), 1);
    drawText(img, fmt::format("1e{:.0f}", d), {15, y + 5});
  }
  for (int i = 0; i <= 5; ++i) {
    const int x = kLeft + w * i / 5;
    cv::line(img, {x, kTop}, {x, kTop + h}, cv::Scalar(235, 235, 235), 1);
    drawText(img, fmt::format("{:.0f}", itMax * i / 5), {x - 20, kTop + h + 20});
  }
  cv::rectangle(img, {kLeft, kTop}, {kLeft + w, kTop + h}, cv::Scalar(150, 150, 150), 1);
  for (std::size_t k = 0; k < series.size(); ++k) {
    const cv::Scalar c = kColours[k % 4];
    const auto& curve = series[k].curve;
    for (std::size_t i = 1; i < curve.size(); ++i) {
      if (!(curve[i - 1].loss > 0.0) || !(curve[i].loss > 0.0)) continue;
      cv::line(img, px(curve[i - 1].iteration, curve[i - 1].loss),
               px(curve[i].iteration, curve[i].loss), c, 2, cv::LINE_AA);
    }
    const double last = curve.empty() ? 0.0 : curve.back().loss;
    drawText(img, fmt::format("{} (final {:.3g})", series[k].label, last),
             {kLeft + w - 300, kTop + 25 + 22 * static_cast<int>(k)}, 0.5, c);
  }
  drawText(img, title, {20, 30}, 0.6, {0, 0, 0});
  drawText(img, "iteration", {kLeft + w / 2 - 30, kHeight - 15});
  drawText(img, "training loss (MSE, normalised units)", {kLeft, kTop - 8});
  savePng(img, pngPath);
}

void writeScatterPlot(const std::vector<Eigen::Vector2d>& truth,
                      const std::vector<Eigen::Vector2d>& estimates, const std::string& pngPath,
                      const std::string& title) {
  Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
  for (const auto* set : {&truth, &estimates}) {
    for (const auto& p : *set) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  if (truth.empty()) lo = hi = Eigen::Vector2d::Zero();
  const Eigen::Vector2d pad = ((hi - lo) * 0.05).cwiseMax(0.01);
  lo -= pad;
  hi += pad;
  const int w = kWidth - kLeft - kRight;
  const int h = kHeight - kTop - kBottom;
  // Equal scale on both axes: x_R (forward) up, y_R (left) to the left.
  const double scale = std::min(w / (hi.y() - lo.y()), h / (hi.x() - lo.x()));
  auto px = [&](const Eigen::Vector2d& p) {
    return cv::Point(
        kLeft + w / 2 - static_cast<int>(std::lround((p.y() - (lo.y() + hi.y()) / 2) * scale)),
        kTop + h / 2 - static_cast<int>(std::lround((p.x() - (lo.x() + hi.x()) / 2) * scale)));
  };
  cv::Mat img(kHeight, kWidth, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::rectangle(img, {kLeft, kTop}, {kLeft + w, kTop + h}, cv::Scalar(150, 150, 150), 1);
  for (std::size_t i = 0; i < truth.size() && i < estimates.size(); ++i) {
    cv::line(img, px(truth[i]), px(estimates[i]), cv::Scalar(170, 170, 170), 1, cv::LINE_AA);
  }
  for (const auto& p : truth)
    cv::circle(img, px(p), 4, cv::Scalar(200, 80, 0), cv::FILLED, cv::LINE_AA);
  for (const auto& p : estimates)
    cv::circle(img, px(p), 3, cv::Scalar(40, 40, 220), cv::FILLED, cv::LINE_AA);
  drawText(img, title, {20, 30}, 0.6, {0, 0, 0});
  drawText(img, "blue: true position, red: estimate; {R} from above, x_R up, y_R left", {20, 50});
  drawText(
      img,
      fmt::format("x_R {:.3f}..{:.3f} m, y_R {:.3f}..{:.3f} m", lo.x(), hi.x(), lo.y(), hi.y()),
      {kLeft, kHeight - 20});
  savePng(img, pngPath);
}

}  // namespace naokick::tool

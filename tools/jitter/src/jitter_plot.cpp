#include "naokick/jitter/jitter_plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <opencv2/imgproc.hpp>

#include "naokick/tool/plot_canvas.hpp"

namespace naokick::tool {
namespace {

constexpr int kWidth = 1000;
constexpr int kHeight = 700;
constexpr int kLeft = 80;
constexpr int kRight = 30;
constexpr int kTop = 60;
constexpr int kBottom = 130;  // axis labels, then one legend row per series
constexpr double kBinsPerDecade = 20.0;

const cv::Scalar kColours[] = {{200, 80, 0}, {40, 160, 40}, {120, 0, 160}, {0, 140, 220}};

// Log-spaced bins (index = floor(20·log10 µs)) so that the microsecond body and the
// millisecond tail both show; a sample below 1 µs goes to the first bin.
std::map<int, std::uint64_t> logBins(const LatencyDistribution& d) {
  std::map<int, std::uint64_t> bins;
  for (const auto& b : d.bins) {
    const double us = std::max(1.0, static_cast<double>(b.lowerUs) + 0.5);
    bins[static_cast<int>(std::floor(kBinsPerDecade * std::log10(us)))] += b.count;
  }
  if (d.overflow > 0)
    bins[static_cast<int>(std::floor(kBinsPerDecade * std::log10(std::max(1.0, d.maxUs))))] +=
        d.overflow;
  return bins;
}

}  // namespace

void writeJitterPlot(const std::vector<PlotSeries>& series, const std::string& pngPath,
                     const std::string& title, double deadlineUs) {
  double maxUs = deadlineUs;
  std::uint64_t maxCount = 1;
  std::vector<std::map<int, std::uint64_t>> binned;
  for (const auto& s : series) {
    binned.push_back(logBins(s.distribution));
    maxUs = std::max(maxUs, s.distribution.maxUs);
    for (const auto& [i, c] : binned.back()) maxCount = std::max(maxCount, c);
  }
  const double xHi = std::ceil(std::log10(maxUs * 1.01));
  const double yHi = std::max(1.0, std::ceil(std::log10(static_cast<double>(maxCount) * 1.01)));
  const int w = kWidth - kLeft - kRight;
  const int h = kHeight - kTop - kBottom;
  auto xOf = [&](double us) {
    return kLeft + static_cast<int>(std::lround(w * std::log10(std::max(1.0, us)) / xHi));
  };
  // Count 1 sits just above the axis so that single outliers stay visible.
  auto yOf = [&](double count) {
    const double l = count < 1.0 ? -0.15 : std::log10(count);
    return kTop + static_cast<int>(std::lround(h * (yHi - l) / (yHi + 0.15)));
  };
  cv::Mat img(kHeight, kWidth, CV_8UC3, cv::Scalar(255, 255, 255));
  for (int d = 0; d <= static_cast<int>(yHi); ++d) {
    const int y = yOf(std::pow(10.0, d));
    cv::line(img, {kLeft, y}, {kLeft + w, y}, cv::Scalar(225, 225, 225), 1);
    drawText(img, d == 0 ? "1" : fmt::format("1e{}", d), {kLeft - 40, y + 5});
  }
  for (int d = 0; d <= static_cast<int>(xHi); ++d) {
    const int x = xOf(std::pow(10.0, d));
    cv::line(img, {x, kTop}, {x, kTop + h}, cv::Scalar(225, 225, 225), 1);
    const std::string label = d < 3 ? fmt::format("{:.0f} us", std::pow(10.0, d))
                                    : fmt::format("{:.0f} ms", std::pow(10.0, d - 3));
    drawText(img, label, {std::min(x - 18, kLeft + w - 45), kTop + h + 20});
  }
  cv::rectangle(img, {kLeft, kTop}, {kLeft + w, kTop + h}, cv::Scalar(150, 150, 150), 1);
  const int xDeadline = xOf(deadlineUs);
  cv::line(img, {xDeadline, kTop}, {xDeadline, kTop + h}, cv::Scalar(0, 0, 230), 2);
  drawText(img, fmt::format("deadline {:.0f} ms", deadlineUs / 1000.0),
           {xDeadline - 120, kTop + 15}, 0.45, {0, 0, 230});

  for (std::size_t k = 0; k < series.size(); ++k) {
    const cv::Scalar c = kColours[k % 4];
    // A step outline per series: overlapping distributions stay readable.
    for (const auto& [i, count] : binned[k]) {
      const int x0 = xOf(std::pow(10.0, i / kBinsPerDecade));
      const int x1 = xOf(std::pow(10.0, (i + 1) / kBinsPerDecade));
      const int y = yOf(static_cast<double>(count));
      cv::line(img, {x0, y}, {x1, y}, c, 2, cv::LINE_AA);
      cv::line(img, {x0, y}, {x0, yOf(0.0)}, c, 1, cv::LINE_AA);
      cv::line(img, {x1, y}, {x1, yOf(0.0)}, c, 1, cv::LINE_AA);
    }
    const auto& d = series[k].distribution;
    const double p50 = d.percentile(0.5), p99 = d.percentile(0.99), p999 = d.percentile(0.999);
    const int markTop = kTop + 30 + 14 * static_cast<int>(k);
    for (const auto& [name, v] : {std::pair{"p50", p50}, {"p99", p99}, {"p99.9", p999}}) {
      const int x = xOf(v);
      drawDashedLine(img, {x, markTop}, {x, kTop + h}, c);
      drawText(img, name, {x + 3, markTop + 10}, 0.35, c);
    }
    drawText(img,
             fmt::format("{} (n {}): p50 {:.0f}, p99 {:.0f}, p99.9 {:.0f}, max {:.0f} us",
                         series[k].label, d.count(), p50, p99, p999, d.maxUs),
             {kLeft, kTop + h + 62 + 18 * static_cast<int>(k)}, 0.45, c);
  }
  drawText(img, title, {20, 30}, 0.6, {0, 0, 0});
  drawText(img, "latency (log)", {kLeft + w / 2 - 40, kTop + h + 40 - 2});
  drawText(img, "count per bin (1/20 decade, log)", {kLeft, kTop - 8});
  savePng(img, pngPath);
}

}  // namespace naokick::tool

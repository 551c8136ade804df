#include "naokick/experiment/experiment_plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "naokick/tool/plot_canvas.hpp"

namespace naokick::tool {
namespace {

/// "1 kick", "20 kicks".
std::string kicksText(int kicks) { return fmt::format("{} kick{}", kicks, kicks == 1 ? "" : "s"); }

/// ", --dms" or ", --dms --given-target" for a run planned from the DMS, else "".
std::string dmsNote(const ExperimentSetup& e) {
  if (!e.dms) return "";
  return e.dmsTarget ? ", --dms" : ", --dms --given-target";
}

/// A sweep figure's subtitle after the simulated note: its placement error, seed and DMS.
std::string runNote(const ExperimentSetup& e) {
  return fmt::format("; placement sigma {:.1f} mm, seed {}{}", e.placementSigmaM * 1e3, e.seed,
                     dmsNote(e));
}

const cv::Scalar kWhite{255, 255, 255};
const cv::Scalar kBlack{0, 0, 0};
const cv::Scalar kFrame{150, 150, 150};
const cv::Scalar kGrid{228, 228, 228};
const cv::Scalar kBand{215, 245, 215};  // ±1.5° around θ
const cv::Scalar kTheta{200, 80, 0};    // blue (BGR)
const cv::Scalar kMean{40, 40, 220};    // red
const cv::Scalar kHit{40, 150, 40};     // green
const cv::Scalar kMiss{0, 140, 240};    // orange
const cv::Scalar kFailed{120, 120, 120};

std::string fixed(double v, int digits) {
  return std::isfinite(v) ? fmt::format("{:.{}f}", v, digits) : std::string("-");
}

/// Grid lines and labels of a vertical value axis across [x0, x1].
void valueGrid(cv::Mat& img, const LinearAxis& y, int x0, int x1, int digits, int ticks = 6) {
  for (const double v : y.ticks(ticks)) {
    const int py = y(v);
    cv::line(img, {x0, py}, {x1, py}, kGrid, 1);
    drawText(img, fixed(v, digits), {x0 - 55, py + 5});
  }
}

void header(cv::Mat& img, const std::string& title, const std::string& subtitle) {
  drawText(img, title, {20, 28}, 0.6, kBlack);
  drawText(img, subtitle, {20, 50}, 0.45, kMean);
}

/// Success fraction as a cell colour: white (0) to green (1); grey when nothing was measured.
cv::Scalar rateColour(double rate) {
  if (!std::isfinite(rate)) return {230, 230, 230};
  const double r = std::clamp(rate, 0.0, 1.0);
  return {255 - 140 * r, 255 - 40 * r, 255 - 140 * r};
}

}  // namespace

void writeDirectionPlot(const ExperimentSetup& e, const ExperimentSummary& s,
                        const std::vector<TrialRecord>& trials, const std::string& pngPath) {
  constexpr int kW = 1000, kH = 640, kL = 90, kR = 30, kT = 80, kB = 110;
  cv::Mat img(kH, kW, CV_8UC3, kWhite);
  const double theta = e.thetaDeg;
  double span = 3.0;  // ± around θ shown: at least twice the band, at most 15°
  for (const TrialRecord& t : trials) {
    if (t.ok()) span = std::max(span, std::abs(wrapDeg(t.directionDeg - theta)) + 0.5);
  }
  span = std::min(span, 15.0);
  const int n = std::max(1, static_cast<int>(trials.size()));
  const LinearAxis x{0.5, n + 0.5, kL, kW - kR};
  const LinearAxis y{theta - span, theta + span, kH - kB, kT};
  cv::rectangle(img, cv::Point(kL, y(theta + kSuccessToleranceDeg)),
                cv::Point(kW - kR, y(theta - kSuccessToleranceDeg)), kBand, cv::FILLED);
  valueGrid(img, y, kL, kW - kR, 1);
  const int step = std::max(1, n / 20);
  for (int i = 1; i <= n; i += step) {
    drawText(img, std::to_string(i), {x(i) - 6, kH - kB + 20});
  }
  cv::line(img, {kL, y(theta)}, {kW - kR, y(theta)}, kTheta, 2, cv::LINE_AA);
  if (std::isfinite(s.meanDeg)) {
    const double mean = theta + wrapDeg(s.meanDeg - theta);
    drawDashedLine(img, {kL, y(mean)}, {kW - kR, y(mean)}, kMean, 2, 10, 6);
  }
  int failed = 0;
  for (const TrialRecord& t : trials) {
    const int px = x(t.index);
    if (!t.ok()) {
      ++failed;  // a miss: marked on the bottom edge
      const int py = kH - kB - 8;
      cv::line(img, {px - 5, py - 5}, {px + 5, py + 5}, kFailed, 2, cv::LINE_AA);
      cv::line(img, {px - 5, py + 5}, {px + 5, py - 5}, kFailed, 2, cv::LINE_AA);
      continue;
    }
    const double dev = wrapDeg(t.directionDeg - theta);
    const bool hit = std::abs(dev) <= kSuccessToleranceDeg;
    const int py = y(theta + std::clamp(dev, -span, span));
    cv::circle(img, {px, py}, 5, hit ? kHit : kMiss, cv::FILLED, cv::LINE_AA);
    if (t.fell) drawText(img, "F", {px + 6, py - 6}, 0.4, kMean);
  }
  cv::rectangle(img, {kL, kT}, {kW - kR, kH - kB}, kFrame, 1);
  header(img,
         fmt::format("Fig. 11 (simulated): rolling direction per trial, ball ({:.2f}, {:.2f}) -> "
                     "target ({:.2f}, {:.2f})",
                     e.setting.ballM.x(), e.setting.ballM.y(), e.setting.targetM.x(),
                     e.setting.targetM.y()),
         fmt::format("{}; '{}', {} kicks, placement sigma {:.1f} mm, seed {}{}", kSimulatedNote,
                     e.setting.label, s.kicks, e.placementSigmaM * 1e3, e.seed, dmsNote(e)));
  drawText(img, "trial number", {kL + (kW - kL - kR) / 2 - 40, kH - kB + 42});
  drawText(img, "rolling direction (deg, {R})", {kL, kT - 8});
  const int ly = kH - 40;
  drawText(img,
           fmt::format("theta {} deg (solid)   mean {} deg (dashed)   std {} deg   floor {} deg",
                       fixed(theta, 2), fixed(s.meanDeg, 2), fixed(s.stdDeg, 2),
                       fixed(e.floorStdDeg, 2)),
           {kL, ly}, 0.5, kBlack);
  drawText(img,
           fmt::format("green band: theta +/- {:.1f} deg; success {}/{} (green dots); orange: "
                       "outside; x: failed trial ({}); F: the robot fell",
                       kSuccessToleranceDeg, s.successes, s.kicks, failed),
           {kL, ly + 22});
  savePng(img, pngPath);
}

void writeTargetYPlot(const std::vector<SettingResult>& settings, const std::string& pngPath) {
  constexpr int kW = 1000, kH = 820, kL = 90, kR = 30;
  constexpr int kTop0 = 80, kTop1 = 300;   // successes panel
  constexpr int kBot0 = 360, kBot1 = 720;  // direction panel
  cv::Mat img(kH, kW, CV_8UC3, kWhite);
  const int n = std::max(1, static_cast<int>(settings.size()));
  const LinearAxis x{-0.5, n - 0.5, kL, kW - kR};
  int kicks = 1;
  double lo = 1e9, hi = -1e9;
  for (const SettingResult& r : settings) {
    kicks = std::max(kicks, r.setup.kicks);
    const double t = r.setup.thetaDeg;
    lo = std::min(lo, t - kSuccessToleranceDeg);
    hi = std::max(hi, t + kSuccessToleranceDeg);
    if (std::isfinite(r.summary.meanDeg)) {
      const double m = t + wrapDeg(r.summary.meanDeg - t);
      const double sd = std::isfinite(r.summary.stdDeg) ? r.summary.stdDeg : 0.0;
      lo = std::min(lo, m - sd);
      hi = std::max(hi, m + sd);
    }
  }
  if (lo > hi) lo = 0.0, hi = 1.0;
  const double pad = 0.05 * (hi - lo) + 0.5;
  // Headroom above a full bar for its "20/20" label, under the panel's title.
  const LinearAxis yCount{0.0, 1.15 * kicks, kTop1, kTop0};
  const LinearAxis yDir{lo - pad, hi + pad, kBot1, kBot0};
  valueGrid(img, yCount, kL, kW - kR, 0, std::min(6, kicks));  // whole counts only
  valueGrid(img, yDir, kL, kW - kR, 1);
  const int half = (x(1) - x(0)) / 2;
  for (int i = 0; i < static_cast<int>(settings.size()); ++i) {
    const SettingResult& r = settings[static_cast<std::size_t>(i)];
    const int px = x(i);
    // Successes: a bar out of the kicks.
    const int bar = std::max(6, half / 2);
    cv::rectangle(img, cv::Point(px - bar, yCount(r.summary.successes)),
                  cv::Point(px + bar, yCount(0.0)), kHit, cv::FILLED);
    drawText(img, fmt::format("{}/{}", r.summary.successes, r.summary.kicks),
             {px - 16, yCount(r.summary.successes) - 6}, 0.45, kBlack);
    // Direction: θ's band, θ, mean ± std.
    const double t = r.setup.thetaDeg;
    cv::rectangle(img, cv::Point(px - half + 4, yDir(t + kSuccessToleranceDeg)),
                  cv::Point(px + half - 4, yDir(t - kSuccessToleranceDeg)), kBand, cv::FILLED);
    cv::line(img, {px - half + 4, yDir(t)}, {px + half - 4, yDir(t)}, kTheta, 2, cv::LINE_AA);
    if (std::isfinite(r.summary.meanDeg)) {
      const double m = t + wrapDeg(r.summary.meanDeg - t);
      if (std::isfinite(r.summary.stdDeg)) {
        const double sd = r.summary.stdDeg;
        cv::line(img, {px, yDir(m - sd)}, {px, yDir(m + sd)}, kMean, 2, cv::LINE_AA);
        for (const double end : {m - sd, m + sd})
          cv::line(img, {px - 8, yDir(end)}, {px + 8, yDir(end)}, kMean, 2, cv::LINE_AA);
      }
      cv::circle(img, {px, yDir(m)}, 5, kMean, cv::FILLED, cv::LINE_AA);
    }
    drawText(img, fmt::format("{:+.2f}", r.setup.setting.targetM.y()), {px - 20, kBot1 + 20});
    if (r.summary.falls > 0)
      drawText(img, fmt::format("{} fell", r.summary.falls), {px - 20, kTop0 + 16}, 0.4, kMean);
  }
  cv::rectangle(img, {kL, kTop0}, {kW - kR, kTop1}, kFrame, 1);
  cv::rectangle(img, {kL, kBot0}, {kW - kR, kBot1}, kFrame, 1);
  const SettingResult* first = settings.empty() ? nullptr : &settings.front();
  header(img,
         fmt::format("Fig. 12 (simulated): target (1.7, p_Ty), ball ({:.2f}, {:.2f}), {} each",
                     first ? first->setup.setting.ballM.x() : 0.0,
                     first ? first->setup.setting.ballM.y() : 0.0, kicksText(kicks)),
         std::string(kSimulatedNote) + (first ? runNote(first->setup) : std::string()));
  drawText(img, fmt::format("successes (within +/- {:.1f} deg of theta)", kSuccessToleranceDeg),
           {kL, kTop0 - 8});
  drawText(img, "rolling direction (deg, {R}): theta (blue) with its band, mean +/- std (red)",
           {kL, kBot0 - 8});
  drawText(img, "target y p_Ty (m)", {kL + (kW - kL - kR) / 2 - 50, kBot1 + 45});
  savePng(img, pngPath);
}

void writeBallGridPlot(const std::vector<SettingResult>& settings, const std::string& pngPath) {
  constexpr int kW = 900, kH = 820, kL = 110, kR = 40, kT = 90, kB = 110;
  cv::Mat img(kH, kW, CV_8UC3, kWhite);
  std::vector<double> xs, ys;
  for (const SettingResult& r : settings) {
    xs.push_back(r.setup.setting.ballM.x());
    ys.push_back(r.setup.setting.ballM.y());
  }
  const auto unique = [](std::vector<double>& v) {
    std::sort(v.begin(), v.end());
    v.erase(
        std::unique(v.begin(), v.end(), [](double a, double b) { return std::abs(a - b) < 1e-9; }),
        v.end());
  };
  unique(xs);
  unique(ys);
  const int cols = std::max<int>(1, static_cast<int>(ys.size()));
  const int rows = std::max<int>(1, static_cast<int>(xs.size()));
  const int cw = (kW - kL - kR) / cols;
  const int ch = (kH - kT - kB) / rows;
  const auto indexOf = [](const std::vector<double>& v, double a) {
    for (std::size_t i = 0; i < v.size(); ++i)
      if (std::abs(v[i] - a) < 1e-9) return static_cast<int>(i);
    return 0;
  };
  int kicks = 0;
  for (const SettingResult& r : settings) {
    kicks = std::max(kicks, r.setup.kicks);
    // Seen from above: x_R (forward) up, y_R (left) to the left — larger y in the left column.
    const int col = cols - 1 - indexOf(ys, r.setup.setting.ballM.y());
    const int row = rows - 1 - indexOf(xs, r.setup.setting.ballM.x());
    const cv::Point a(kL + col * cw, kT + row * ch);
    const cv::Point b(a.x + cw, a.y + ch);
    cv::rectangle(img, a, b, rateColour(r.summary.successRate), cv::FILLED);
    cv::rectangle(img, a, b, kFrame, 1);
    const ExperimentSummary& s = r.summary;
    const double err =
        std::isfinite(s.meanDeg) ? wrapDeg(s.meanDeg - r.setup.thetaDeg) : kExperimentNaN;
    drawText(img, fmt::format("{}/{}", s.successes, s.kicks), {a.x + 12, a.y + 34}, 0.9, kBlack);
    drawText(img, fmt::format("theta {} deg", fixed(r.setup.thetaDeg, 2)), {a.x + 12, a.y + 62});
    drawText(img, fmt::format("mean - theta {} deg", fixed(err, 2)), {a.x + 12, a.y + 84});
    drawText(
        img,
        fmt::format("std {} (floor {}) deg", fixed(s.stdDeg, 2), fixed(r.setup.floorStdDeg, 2)),
        {a.x + 12, a.y + 106});
    drawText(img, fmt::format("falls {}, failed {}", s.falls, s.kicks - s.ok),
             {a.x + 12, a.y + 128}, 0.45, s.falls > 0 ? kMean : cv::Scalar(60, 60, 60));
  }
  for (int c = 0; c < static_cast<int>(ys.size()); ++c) {
    const int col = cols - 1 - c;
    drawText(img, fmt::format("{:+.2f}", ys[static_cast<std::size_t>(c)]),
             {kL + col * cw + cw / 2 - 22, kH - kB + 22});
  }
  for (int r = 0; r < static_cast<int>(xs.size()); ++r) {
    const int row = rows - 1 - r;
    drawText(img, fmt::format("{:.2f}", xs[static_cast<std::size_t>(r)]),
             {kL - 50, kT + row * ch + ch / 2 + 5});
  }
  const SettingResult* first = settings.empty() ? nullptr : &settings.front();
  header(img,
         fmt::format("Fig. 13 (simulated): successes per ball position, target ({:.2f}, {:.2f}), "
                     "{} each",
                     first ? first->setup.setting.targetM.x() : 0.0,
                     first ? first->setup.setting.targetM.y() : 0.0, kicksText(kicks)),
         std::string(kSimulatedNote) + (first ? runNote(first->setup) : std::string()));
  drawText(img, "ball y_R (m), seen from above: +y (left) to the left", {kL, kH - kB + 48});
  drawText(img, "ball x_R (m, forward)", {20, kT - 12});
  drawText(img,
           fmt::format("cell: successes within +/- {:.1f} deg of theta (colour: rate, white 0 to "
                       "green 1)",
                       kSuccessToleranceDeg),
           {kL, kH - 30});
  savePng(img, pngPath);
}

}  // namespace naokick::tool

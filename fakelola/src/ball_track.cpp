#include "naokick/fakelola/ball_track.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace naokick::fakelola {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

/// An angle in degrees wrapped to (−180, 180].
double wrapDeg(double deg) {
  double w = std::remainder(deg, 360.0);  // [−180, 180]
  if (w <= -180.0) w += 360.0;
  return w;
}

/// atan2 in degrees, (−180, 180]: atan2(−0, −1) is −180.
double degreesOf(const Eigen::Vector2d& v) { return wrapDeg(std::atan2(v.y(), v.x()) * kRadToDeg); }

nlohmann::json numberOrNull(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

}  // namespace

BallTrack::BallTrack(BallTrackOptions options) : options_(options) {
  samples_.reserve(options_.maxSamples);
}

void BallTrack::add(double timeS, const Eigen::Vector2d& ballXyM) {
  const bool finite = std::isfinite(timeS) && ballXyM.allFinite();
  const bool inOrder = samples_.empty() || timeS > samples_.back().t;
  if (samples_.size() >= options_.maxSamples || !finite || !inOrder) {
    ++dropped_;
    return;
  }
  samples_.push_back({timeS, ballXyM});  // within the reserved capacity: no allocation
}

void BallTrack::reset() {
  samples_.clear();
  dropped_ = 0;
}

double BallTrack::speedAt(std::size_t i, std::size_t earliest) const {
  if (i == 0) return 0.0;
  const double from = samples_[i].t - options_.stopBaselineS;
  std::size_t j = i - 1;  // at least one frame back, even across a gap in the samples
  while (j > earliest && samples_[j - 1].t >= from) --j;
  return (samples_[i].p - samples_[j].p).norm() / (samples_[i].t - samples_[j].t);
}

std::optional<std::size_t> BallTrack::firstStoppedFrom(std::size_t from,
                                                       std::size_t contact) const {
  for (std::size_t i = from; i < samples_.size(); ++i) {
    if (speedAt(i, contact) < options_.stopSpeedMps) return i;
  }
  return std::nullopt;
}

double BallTrack::pathLength() const {
  double length = 0.0;
  Eigen::Vector2d anchor = samples_.front().p;
  for (const Sample& s : samples_) {
    const double step = (s.p - anchor).norm();
    if (step >= options_.pathStepM) {
      length += step;
      anchor = s.p;
    }
  }
  return length + (samples_.back().p - anchor).norm();  // never shorter than the distance
}

std::size_t BallTrack::contactIndex(std::size_t kick) const {
  // The contact: the start of the departure that became the kick, walked back from the first
  // sample past the kicked threshold, 1 mm from the mean of the samples before that one. For
  // a clean track that is the first sample past 1 mm of the first sample; but 1 mm is only
  // 1.4 σ of the difference of two samples with 0.5 mm noise, and a first sample 1 mm off
  // would put every sample past it. The mean is good to σ/√n; an early nudge that came back
  // does not count either.
  Eigen::Vector2d still = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < kick; ++i) still += samples_[i].p;
  still = kick > 0 ? Eigen::Vector2d(still / static_cast<double>(kick)) : samples_.front().p;
  std::size_t contact = kick;
  while (contact > 0 && (samples_[contact - 1].p - still).norm() > options_.contactThresholdM) {
    --contact;
  }
  return contact;
}

void BallTrack::fitDirection(std::size_t first, std::size_t end, BallOutcome& o) const {
  o.fitPoints = static_cast<int>(end - first);
  const bool spread =
      end > first && (samples_[end - 1].p - samples_[first].p).norm() >= options_.contactThresholdM;
  if (o.fitPoints < 3 || !spread) {
    o.directionDeg = degreesOf(o.finalXyM - o.restXyM);
    o.fitMethod = "endpoints";
    return;
  }
  // Total least squares: the principal axis of the points, oriented along the roll.
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (std::size_t i = first; i < end; ++i) mean += samples_[i].p;
  mean /= static_cast<double>(o.fitPoints);
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (std::size_t i = first; i < end; ++i) {
    const Eigen::Vector2d d = samples_[i].p - mean;
    scatter += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(scatter);  // ascending
  Eigen::Vector2d axis = eig.eigenvectors().col(1);
  if (axis.dot(samples_[end - 1].p - samples_[first].p) < 0.0) axis = -axis;
  o.directionDeg = degreesOf(axis);
  o.fitRmsM = std::sqrt(std::max(0.0, eig.eigenvalues()(0)) / o.fitPoints);
  o.fitMethod = "line";
}

void BallTrack::fitSpeed(std::size_t first, std::size_t contact, BallOutcome& o) const {
  // A least-squares line of position against time over the speed window, i.e. the mean
  // velocity there, which under constant deceleration is the speed at the window's mean time.
  // Chosen over the largest frame-to-frame speed, which picks the largest noise spike (0.5 mm
  // of noise is ±0.06 m/s frame to frame, always biased up by the max) and can land in the
  // push; the line averages 8 samples (at 12 ms) and leaves the push out.
  const std::size_t n = samples_.size();
  const double tContact = samples_[contact].t;
  std::size_t speedEnd = first;
  while (speedEnd < n &&
         samples_[speedEnd].t <= tContact + options_.skipS + options_.speedWindowS + 1e-9) {
    ++speedEnd;
  }
  std::size_t speedFirst = first;
  if (speedEnd - speedFirst < 2) {  // the track ends right after contact: take all of it
    speedFirst = contact > 0 ? contact - 1 : contact;
    speedEnd = n;
  }
  if (speedEnd - speedFirst < 2) return;
  const auto m = static_cast<double>(speedEnd - speedFirst);
  double tMean = 0.0;
  Eigen::Vector2d pMean = Eigen::Vector2d::Zero();
  for (std::size_t i = speedFirst; i < speedEnd; ++i) {
    tMean += samples_[i].t;
    pMean += samples_[i].p;
  }
  tMean /= m;
  pMean /= m;
  double stt = 0.0;
  Eigen::Vector2d stp = Eigen::Vector2d::Zero();
  for (std::size_t i = speedFirst; i < speedEnd; ++i) {
    const double dt = samples_[i].t - tMean;
    stt += dt * dt;
    stp += dt * (samples_[i].p - pMean);
  }
  o.speedMps = (stp / stt).norm();
  o.speedTimeS = tMean;
}

BallOutcome BallTrack::outcome() const {
  BallOutcome o;
  o.samples = samples_.size();
  o.dropped = dropped_;
  if (samples_.empty()) return o;

  const std::size_t n = samples_.size();
  const Eigen::Vector2d rest = samples_.front().p;
  const auto away = [&](std::size_t i) { return (samples_[i].p - rest).norm(); };
  o.restXyM = rest;
  o.finalXyM = samples_.back().p;
  o.distanceM = (o.finalXyM - rest).norm();
  o.pathLengthM = pathLength();

  std::size_t kick = 0;
  while (kick < n && away(kick) <= options_.kickedThresholdM) ++kick;
  if (kick == n) {
    o.rolling = speedAt(n - 1, 0) >= options_.stopSpeedMps;
    return o;
  }
  o.kicked = true;
  const std::size_t contact = contactIndex(kick);
  const double tContact = samples_[contact].t;
  o.contactTimeS = tContact;
  o.rolling = speedAt(n - 1, contact) >= options_.stopSpeedMps;

  // The roll: from the skip until the ball stops (the stopped sample is still in) or the window
  // ends, whichever comes first. The stop, however long the roll, is also the stop time.
  std::size_t first = contact;
  while (first < n && samples_[first].t < tContact + options_.skipS) ++first;
  std::size_t windowEnd = first;
  while (windowEnd < n && samples_[windowEnd].t <= tContact + options_.windowS) ++windowEnd;
  const std::optional<std::size_t> stop = firstStoppedFrom(first, contact);
  fitDirection(first, stop && *stop < windowEnd ? *stop + 1 : windowEnd, o);
  fitSpeed(first, contact, o);
  if (!o.rolling && stop) o.stopTimeS = samples_[*stop].t;
  return o;
}

nlohmann::json toJson(const BallOutcome& o) {
  const auto xy = [&](const Eigen::Vector2d& v) {
    return o.samples == 0 ? nlohmann::json(nullptr) : nlohmann::json::array({v.x(), v.y()});
  };
  return {
      {"kicked", o.kicked},
      {"contact_time_s", numberOrNull(o.contactTimeS)},
      {"direction_deg", numberOrNull(o.directionDeg)},
      {"speed_mps", o.speedMps},
      {"speed_time_s", numberOrNull(o.speedTimeS)},
      {"distance_m", o.distanceM},
      {"path_length_m", o.pathLengthM},
      {"fit_points", o.fitPoints},
      {"fit_rms_m", o.fitRmsM},
      {"fit_method", o.fitMethod},
      {"rolling", o.rolling},
      {"stop_time_s", numberOrNull(o.stopTimeS)},
      {"rest_xy_m", xy(o.restXyM)},
      {"final_xy_m", xy(o.finalXyM)},
      {"samples", o.samples},
      {"dropped", o.dropped},
  };
}

AngleStats angleStats(std::span<const double> directionsDeg, double thetaDeg, double toleranceDeg) {
  AngleStats s;
  s.n = static_cast<int>(directionsDeg.size());
  if (s.n == 0) return s;
  // Deviations from θ, wrapped: the mean and spread of angles without a jump at ±180°.
  int finite = 0;
  int hits = 0;
  double sum = 0.0;
  for (const double d : directionsDeg) {
    if (!std::isfinite(d)) continue;
    const double dev = wrapDeg(d - thetaDeg);
    ++finite;
    sum += dev;
    if (std::abs(dev) <= toleranceDeg) ++hits;
  }
  s.successRate = static_cast<double>(hits) / s.n;
  if (finite == 0) return s;
  const double meanDev = sum / finite;
  s.meanDeg = wrapDeg(thetaDeg + meanDev);
  if (finite < 2) return s;
  double squares = 0.0;
  for (const double d : directionsDeg) {
    if (!std::isfinite(d)) continue;
    const double r = wrapDeg(d - thetaDeg) - meanDev;
    squares += r * r;
  }
  s.stdDeg = std::sqrt(squares / (finite - 1));
  return s;
}

}  // namespace naokick::fakelola

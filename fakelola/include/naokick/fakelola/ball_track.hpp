#pragma once
// BallTrack: the kicked ball's rolling direction, speed and distance from its sampled path.
// The paper judges a kick by the direction the ball rolls in against the planned angle θ, so
// the direction is a line fitted to the roll, not the first step (that is the foot's push).
// Positions are the ball's ground point in the robot frame {R}: x forward, y left, metres.

#include <Eigen/Core>
#include <cstddef>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace naokick::fakelola {

struct BallTrackOptions {
  std::size_t maxSamples = 10000;    // 120 s at 12 ms (an approach and its kick); later dropped
  double kickedThresholdM = 0.005;   // this far from rest: kicked
  double contactThresholdM = 0.001;  // the first sample this far from rest marks the contact
  double skipS = 0.05;               // after contact, left out of the fit: the foot still pushes
  double windowS = 1.5;              // the fit ends this long after contact at the latest
  double stopSpeedMps = 0.02;        // slower than this the ball has stopped
  // The speed that decides "stopped": displacement over this long, not frame to frame, so
  // that 0.5 mm of position noise (0.06 m/s frame to frame) does not keep a still ball rolling.
  double stopBaselineS = 0.2;
  double speedWindowS = 0.1;  // the speed: a line fitted to position over this after the skip
  // The path length adds a step only once the ball is this far from the last counted point, so
  // that noise on a ball at rest does not add up to metres.
  double pathStepM = 0.005;
};

inline constexpr double kBallTrackNaN = std::numeric_limits<double>::quiet_NaN();

struct BallOutcome {
  bool kicked = false;
  double contactTimeS = kBallTrackNaN;  // NaN unless kicked
  double directionDeg = kBallTrackNaN;  // atan2(dy, dx) in {R}, (−180, 180]; NaN unless kicked
  double speedMps = 0.0;                // 0 unless kicked
  // The time speedMps belongs to: the middle of the speed window, ~0.1 s after contact. Under
  // rolling friction a the speed at contact is higher by a · (speedTimeS − contactTimeS).
  double speedTimeS = kBallTrackNaN;
  double distanceM = 0.0;    // straight line, rest to the last sample
  double pathLengthM = 0.0;  // summed in steps of at least pathStepM, plus the last part step
  int fitPoints = 0;         // the samples of the roll (also when too few for "line")
  double fitRmsM = 0.0;      // perpendicular RMS residual of the line: a curved path shows here
  std::string fitMethod = "none";  // "line", "endpoints" (fewer than 3 points), "none"
  bool rolling = false;            // still faster than stopSpeedMps at the last sample
  // The first sample after the push at which the ball had stopped (slower than stopSpeedMps):
  // distanceM is then the whole roll. NaN while it still rolls at the last sample or unkicked.
  double stopTimeS = kBallTrackNaN;
  Eigen::Vector2d restXyM = Eigen::Vector2d::Zero();   // the first sample
  Eigen::Vector2d finalXyM = Eigen::Vector2d::Zero();  // the last sample
  std::size_t samples = 0;
  std::size_t dropped = 0;  // buffer full, a non-finite value, or a time not after the last
};

/// The ball's path during one kick trial, one sample a frame.
class BallTrack {
 public:
  explicit BallTrack(BallTrackOptions options = {});

  /// One frame's ball position. Allocation-free (the buffer is reserved up front); times must
  /// increase. Beyond maxSamples, non-finite or out-of-order samples are dropped and counted.
  void add(double timeS, const Eigen::Vector2d& ballXyM);
  /// Forgets the samples (keeps the buffer), for the next trial.
  void reset();

  /// The whole judgement. Not real-time: it walks every sample (still allocation-free).
  BallOutcome outcome() const;

  std::size_t size() const { return samples_.size(); }
  std::size_t dropped() const { return dropped_; }
  const BallTrackOptions& options() const { return options_; }

 private:
  struct Sample {
    double t;
    Eigen::Vector2d p;
  };

  /// Speed at sample i over the stop baseline, looking back no further than sample `earliest`
  /// (the contact: the rest before it would slow the average) but at least one frame.
  double speedAt(std::size_t i, std::size_t earliest) const;
  /// The first sample from `from` on that is slower than stopSpeedMps (speedAt back to
  /// `contact`); none while the ball rolls to the last sample without a stop.
  std::optional<std::size_t> firstStoppedFrom(std::size_t from, std::size_t contact) const;
  double pathLength() const;
  /// The contact sample, walked back from `kick`, the first sample past the kicked threshold.
  std::size_t contactIndex(std::size_t kick) const;
  /// o.directionDeg (and the fit's points and RMS) from the roll's samples [first, end).
  void fitDirection(std::size_t first, std::size_t end, BallOutcome& o) const;
  /// o.speedMps and o.speedTimeS from the speed window that starts at sample `first`.
  void fitSpeed(std::size_t first, std::size_t contact, BallOutcome& o) const;

  BallTrackOptions options_;
  std::vector<Sample> samples_;
  std::size_t dropped_ = 0;
};

/// Keys kicked, contact_time_s, direction_deg, speed_mps, speed_time_s, distance_m,
/// path_length_m, fit_points, fit_rms_m, fit_method, rolling, stop_time_s, rest_xy_m,
/// final_xy_m, samples, dropped. Undefined numbers (NaN: no kick, no sample) are null.
nlohmann::json toJson(const BallOutcome& outcome);

struct AngleStats {
  double meanDeg = kBallTrackNaN;
  double stdDeg = kBallTrackNaN;  // sample standard deviation (n − 1)
  double successRate = kBallTrackNaN;
  int n = 0;
};

/// Directions of n trials against the planned θ. successRate is the fraction within
/// ±toleranceDeg of θ (inclusive), the paper's success criterion. Angles are taken as
/// deviations from θ wrapped to (−180, 180], so 179° and −179° are 2° apart; meanDeg is wrapped
/// to (−180, 180] too. A non-finite direction (a trial whose ball was not kicked) is a trial
/// that missed: it counts in n and in successRate, not in meanDeg or stdDeg.
/// n = 0: everything NaN. One finite direction: meanDeg is it, stdDeg is NaN (n − 1 = 0).
AngleStats angleStats(std::span<const double> directionsDeg, double thetaDeg,
                      double toleranceDeg = 1.5);

}  // namespace naokick::fakelola

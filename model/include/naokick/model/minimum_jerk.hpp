#pragma once
// The smooth profiles the planned motions share: the minimum-jerk blend (zero velocity and
// acceleration at both ends) and the swing sole's lift.

namespace naokick::model {

/// Minimum-jerk blend 10s³ − 15s⁴ + 6s⁵ of s ∈ [0, 1] (clamped); its peak slope is 1.875 (at
/// s = ½). Real-time safe.
double minimumJerk(double s);
inline constexpr double kMinimumJerkPeakSlope = 1.875;

/// 16 s²(1 − s)²: a bump from 0 to 1 at s = ½ and back, with zero slope at both ends (a swing
/// sole's lift over its step, in the kick and the walk). Real-time safe.
constexpr double liftBump(double s) { return 16.0 * s * s * (1.0 - s) * (1.0 - s); }

}  // namespace naokick::model

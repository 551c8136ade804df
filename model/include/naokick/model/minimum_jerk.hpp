#pragma once
// The minimum-jerk blend: zero velocity and acceleration at both ends.

namespace naokick::model {

/// Minimum-jerk blend 10s³ − 15s⁴ + 6s⁵ of s ∈ [0, 1] (clamped); its peak slope is 1.875 (at
/// s = ½). Real-time safe.
double minimumJerk(double s);
inline constexpr double kMinimumJerkPeakSlope = 1.875;

}  // namespace naokick::model

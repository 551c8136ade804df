#pragma once
// The CoM from the ZMP: Kajita's preview control of the cart-table model (the CoM at a constant
// height z_c, its jerk the input, ZMP = CoM − z_c / g · CoM''), as an infinite-horizon LQ
// tracker of the ZMP reference whose future is known for `horizon` cycles. Used to plan: the
// whole reference is known before the walk starts.

#include <Eigen/Core>
#include <vector>

namespace naokick::walk {

struct PreviewWeights {
  double trackingWeight = 1.0;  // on (ZMP − reference)²
  double jerkWeight = 1e-6;     // on the jerk²
};

/// The controller's gains for one cycle time, CoM height and horizon: u = −K x + Σ f_j r_{k+j}.
struct PreviewGains {
  double dtS = 0.0;
  double comHeightM = 0.0;
  Eigen::RowVector3d stateGain = Eigen::RowVector3d::Zero();  // K
  std::vector<double> previewGain;                            // f_1 … f_N
};

/// Solves the Riccati equation by iteration and the preview gains from it. Not real-time safe.
[[nodiscard]] PreviewGains previewGains(double dtS, double comHeightM, std::size_t horizon,
                                        const PreviewWeights& weights);

/// One axis's CoM trajectory (position, velocity, acceleration per cycle) for the ZMP reference
/// `reference` (one value a cycle), starting at rest at `startM`. The reference is held at its
/// last value beyond its end.
[[nodiscard]] std::vector<Eigen::Vector3d> comForZmp(const PreviewGains& gains,
                                                     const std::vector<double>& reference,
                                                     double startM);
/// The same from the state `start` (position, velocity, acceleration): a walk carried on.
[[nodiscard]] std::vector<Eigen::Vector3d> comForZmp(const PreviewGains& gains,
                                                     const std::vector<double>& reference,
                                                     const Eigen::Vector3d& start);

/// The cart-table's ZMP of a CoM state.
[[nodiscard]] double zmpOf(const PreviewGains& gains, const Eigen::Vector3d& com);

}  // namespace naokick::walk

#pragma once
// The point of the foot's front contour that meets the ball: where the contour's outward normal
// is parallel to the kick direction K (the paper's §III-B).
//
// Sign convention: for x = f(y) the outward normal is (1, −f′(y)) normalised, so a flat,
// unyawed foot meets a kick along K = (cos θ, sin θ, 0) where f′(y) = −tan θ. The paper writes
// f′(y) = tan θ; taken literally that lands on the outer side of the foot (design.md).

#include <Eigen/Core>
#include <string>
#include <string_view>

#include "naokick/model/foot_contour.hpp"
#include "naokick/model/side.hpp"

namespace naokick::kick {

using model::ContourSample;
using model::FootContour;
using model::Side;
using model::YRangeM;

enum class ContactReason {
  Ok,
  InvalidInput,    // K not horizontal-ish / not finite, or the sole rotation is not a rotation
  NoMatchInRange,  // no contour point in the fitted range has its normal along K
};
std::string_view reasonName(ContactReason r);

struct [[nodiscard]] FootContact {
  ContactReason reason = ContactReason::InvalidInput;
  std::string message;
  /// (f(y), y, contactHeightM) in the sole frame of the kicking foot.
  Eigen::Vector3d contactInSoleM = Eigen::Vector3d::Zero();
  Eigen::Vector3d normalInSole = Eigen::Vector3d::UnitX();
  Eigen::Vector3d normalInRobot = Eigen::Vector3d::UnitX();  // R_sole · normalInSole
  double slope = 0.0;      // f′(y) of that foot's contour at the contact
  bool innerSide = false;  // y on the side towards the other foot (y_sole > 0 for the right)
  /// The angle between normalInRobot and K: 0 for a flat foot, the normal's tilt out of the
  /// horizontal when the foot is rolled or pitched.
  double normalToKickRad = 0.0;
  [[nodiscard]] bool ok() const { return reason == ContactReason::Ok; }
};

/// The contact point on the contour of `foot` for a kick along `kickDirectionInRobot` (only its
/// horizontal part is used), with the sole oriented by `soleRotationInRobot` (sole → {R}).
///
/// The foot's front is the contour extruded along the sole's z, so its surface normal at
/// (f(y), y, z) is n = (1, −f′(y), 0)/‖·‖ in the sole frame, at any height. The contact is the
/// y where R_sole·n has no horizontal component across K: (R_sole·n)·(−sin θ, cos θ, 0) = 0,
/// with R_sole·n facing along K. For R_sole = I this is f′(y) = −tan θ; for a roll φ about the
/// sole's x, f′(y) = −tan θ / cos φ. The condition is linear in f′(y), so the roots are those
/// of a polynomial; they are bracketed on a grid and bisected. A root on the inner side is
/// taken first (the paper kicks with the inner side), else the outer one.
///
/// contactHeightM is the height above the sole at which the foot meets the ball. Real-time
/// safe when it succeeds; a failure's text allocates.
[[nodiscard]] FootContact solveFootContact(const FootContour& contour, Side foot,
                                           const Eigen::Matrix3d& soleRotationInRobot,
                                           const Eigen::Vector3d& kickDirectionInRobot,
                                           double contactHeightM);

}  // namespace naokick::kick

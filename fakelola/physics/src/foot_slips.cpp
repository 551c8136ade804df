#include "naokick/physics/foot_slips.hpp"

#include <algorithm>
#include <cmath>

#include "naokick/model/rotation.hpp"

namespace naokick::physics {

void FootSlips::add(const std::array<SoleContact, 2>& soles,
                    const std::array<Eigen::Isometry3d, 2>& feet) {
  for (std::size_t k = 0; k < 2; ++k) {
    Side& s = side_[k];
    const bool bears = soles[k].normalN >= bearingN_;
    const double yawRad = model::rpyFromRotation(feet[k].linear()).z();
    if (s.have && s.bore && bears) {
      // Where last tick's point under the centre of pressure is now, seen from above.
      const double stepM = (feet[k] * s.copInFootM - s.copInWorldM).head<2>().norm();
      s.slipM += stepM;
      s.maxStepM = std::max(s.maxStepM, stepM);
      s.turnRad += std::remainder(yawRad - s.yawRad, 2.0 * M_PI);
      ++s.bearingTicks;
    }
    s.yawRad = yawRad;
    s.have = true;
    s.bore = bears;
    s.copInWorldM = soles[k].copInWorldM;
    s.copInFootM = feet[k].inverse() * soles[k].copInWorldM;
  }
}

}  // namespace naokick::physics

#include "naokick/model/minimum_jerk.hpp"

#include <algorithm>

namespace naokick::model {

double minimumJerk(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * s * (10.0 + s * (-15.0 + 6.0 * s));
}

}  // namespace naokick::model

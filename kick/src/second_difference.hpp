#pragma once
// The second derivative of a quantity sampled at three instants t0 < t1 < t2 (steps h1 = t1 − t0,
// h2 = t2 − t1, unequal allowed: the search skips ticks), at the middle one.

namespace naokick::kick {

template <class T>
T secondDifference(const T& x0, const T& x1, const T& x2, double h1, double h2) {
  return 2.0 * ((x2 - x1) / h2 - (x1 - x0) / h1) / (h1 + h2);
}

}  // namespace naokick::kick

#include "naokick/model/centre_of_pressure.hpp"

#include <algorithm>

namespace naokick::model {

std::optional<Eigen::Vector2d> centreOfPressure(const FsrLayout& layout, Side side,
                                                const std::array<float, 4>& kg, double minKg) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  double total = 0.0;
  for (std::size_t i = 0; i < 4; ++i) {
    const double w = std::max(0.0, static_cast<double>(kg[i]));  // NaN → 0 as well
    sum += w * layout.positionInSoleM(side, i);
    total += w;
  }
  if (total <= 0.0 || total < minKg) return std::nullopt;  // total is never NaN: w ≥ 0
  return Eigen::Vector2d(sum / total);
}

Eigen::Vector2d clampToFsrRectangle(const FsrLayout& layout, Side side, const Eigen::Vector2d& pM) {
  // The rectangle inside all four sensors, in this foot's sole frame (LoLA's order FL FR RL RR).
  const auto at = [&](std::size_t i) { return layout.positionInSoleM(side, i); };
  const double front = std::min(at(0).x(), at(1).x());
  const double rear = std::max(at(2).x(), at(3).x());
  const double left = std::min(at(0).y(), at(2).y());
  const double right = std::max(at(1).y(), at(3).y());
  return {std::clamp(pM.x(), rear, front), std::clamp(pM.y(), right, left)};
}

std::array<float, 4> footFsrKg(const std::array<float, 8>& fsr, Side side) {
  const std::size_t base = side == Side::Left ? 0 : 4;
  return {fsr[base], fsr[base + 1], fsr[base + 2], fsr[base + 3]};
}

}  // namespace naokick::model

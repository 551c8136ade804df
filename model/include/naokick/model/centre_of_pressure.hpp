#pragma once
// A foot's centre of pressure from its four force sensors (LoLA `FSR`, kg), and the rectangle
// the sensors can place it in. Real-time safe.

#include <Eigen/Core>
#include <array>
#include <optional>

#include "naokick/model/robot_model.hpp"

namespace naokick::model {

/// The centre of pressure in that foot's sole frame: the mean of the sensors' positions weighted
/// by their readings (kg, LoLA's FL FR RL RR). nullopt when they carry less than `minKg` in all
/// (the foot is in the air, or the sensors are dead). Negative readings count as zero.
std::optional<Eigen::Vector2d> centreOfPressure(const FsrLayout& layout, Side side,
                                                const std::array<float, 4>& kg, double minKg);

/// The point moved into the rectangle inside that foot's four sensors: the nearest place a
/// centre of pressure measured by them can be (a ZMP ahead of the front sensors reads as on
/// their line).
Eigen::Vector2d clampToFsrRectangle(const FsrLayout& layout, Side side, const Eigen::Vector2d& pM);

/// The four readings of that side's foot out of LoLA's eight.
std::array<float, 4> footFsrKg(const std::array<float, 8>& fsr, Side side);

}  // namespace naokick::model

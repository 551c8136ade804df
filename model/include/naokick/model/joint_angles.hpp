#pragma once
// A value per joint for the whole body, in LoLA order: the one JointAngles.

#include "naokick/lola/joints.hpp"

namespace naokick::model {

using JointAngles = lola::JointArray<double>;     // rad
using JointStiffness = lola::JointArray<double>;  // 0–1

}  // namespace naokick::model

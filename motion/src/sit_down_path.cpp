#include "naokick/motion/sit_down_path.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "naokick/model/stand_posture.hpp"

namespace naokick::motion {

std::vector<JointAngles> sitDownWaypoints(const model::RobotModel& model,
                                          const model::JointLimits& limits,
                                          const JointAngles& standPosture,
                                          const JointAngles& sitUpperBody,
                                          const model::StandNumbers& crouch, int count,
                                          const std::string& where) {
  const model::StandNumbers& st = model.stand;
  std::vector<JointAngles> out;
  out.reserve(static_cast<std::size_t>(count));
  for (int k = 1; k <= count; ++k) {
    const double s = static_cast<double>(k) / count;
    auto blend = [s](double a, double b) { return a + s * (b - a); };
    model::StandNumbers n = st;
    n.hipHeightM = blend(st.hipHeightM, crouch.hipHeightM);
    n.torsoPitchRad = blend(st.torsoPitchRad, crouch.torsoPitchRad);
    n.comForwardM = blend(st.comForwardM, crouch.comForwardM);
    JointAngles upper{};
    for (std::size_t i = 0; i < lola::kJointCount;
         ++i)  // clamped: a blend of two limits may round out
      upper[i] =
          std::clamp(blend(standPosture[i], sitUpperBody[i]), limits[i].minRad, limits[i].maxRad);
    out.push_back(model::postureWithComOverFeet(
        model, limits, upper, n,
        fmt::format("{} (waypoint {} of {}: hips at {:.3f} m, torso pitch {:.3f} rad)", where, k,
                    count, n.hipHeightM, n.torsoPitchRad)));
  }
  return out;
}

}  // namespace naokick::motion

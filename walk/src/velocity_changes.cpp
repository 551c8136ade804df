#include "naokick/walk/velocity_changes.hpp"

#include <fmt/format.h>

#include <Eigen/Core>
#include <random>
#include <stdexcept>

#include "naokick/config/number_list.hpp"

namespace naokick::walk {

std::vector<VelocityChange> parseVelocityChanges(const std::string& text, std::string_view option) {
  std::vector<VelocityChange> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(';', start), text.size());
    const std::string item = text.substr(start, end - start);
    start = end + 1;
    const std::size_t colon = item.find(':');
    if (colon == std::string::npos) {
      throw std::invalid_argument(
          fmt::format("{}: '{}' is not T:vx,vy,ω (a time, a colon, three speeds)", option, item));
    }
    const std::vector<double> t = config::parseNumberList(item.substr(0, colon), 1, option);
    const std::vector<double> v = config::parseNumberList(item.substr(colon + 1), 3, option);
    const double last = out.empty() ? -1.0 : out.back().atS;
    if (!(t[0] > last) || (out.empty() && t[0] != 0.0)) {
      throw std::invalid_argument(fmt::format(
          "{}: '{}': the times must start at 0 and rise (the first is the walk's start)", option,
          item));
    }
    out.push_back({t[0], v[0], v[1], v[2]});
  }
  return out;
}

std::vector<VelocityChange> randomVelocityChanges(std::uint64_t seed, double forS,
                                                  const WalkConfig& c, double share, double minGapS,
                                                  double maxGapS) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> gap(minGapS, maxGapS);
  std::vector<VelocityChange> out;
  for (double t = 0.0; t < forS; t += gap(rng)) {
    Eigen::Vector3d u;
    do {  // uniform in the unit ball, by rejection
      u = {unit(rng), unit(rng), unit(rng)};
    } while (u.squaredNorm() > 1.0);
    u *= share;
    out.push_back({t, u.x() * (u.x() >= 0.0 ? c.forwardMps : c.backwardMps), u.y() * c.sidewaysMps,
                   u.z() * c.turnRadPerS});
  }
  return out;
}

}  // namespace naokick::walk

#include "naokick/physics/push.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "naokick/config/number_list.hpp"
#include "naokick/lola/cycle.hpp"

namespace naokick::physics {

namespace {

[[noreturn]] void fail(std::string_view option, std::string_view spec, std::string_view why) {
  throw std::invalid_argument(fmt::format("{} '{}': {}", option, spec, why));
}

/// `text` read as `count` numbers, an error naming the option and the whole spec.
std::vector<double> numbers(std::string_view option, std::string_view spec, std::string_view text,
                            std::size_t count, std::string_view what) {
  try {
    return config::parseNumberList(text, count, what);
  } catch (const config::NumberListError& e) {
    fail(option, spec, e.what());
  }
}

/// The checks both spellings share: a time ≥ 0, a duration > 0, a force ≤ kMaxPushForceN.
Push checked(std::string_view option, std::string_view spec, double atS, Eigen::Vector2d forceN,
             double durationS) {
  if (atS < 0.0) fail(option, spec, fmt::format("the time {} s is before the first frame", atS));
  if (!(durationS > 0.0))
    fail(option, spec, fmt::format("the duration {} s is not > 0", durationS));
  if (forceN.norm() > kMaxPushForceN)
    fail(option, spec,
         fmt::format("a force of {:.1f} N is over the {:.0f} N a push may have", forceN.norm(),
                     kMaxPushForceN));
  Push p;
  p.atS = atS;
  p.forceN = forceN;
  p.durationS = durationS;
  return p;
}

}  // namespace

Push parsePushAt(std::string_view spec) {
  constexpr std::string_view kOption = "--push-at";
  std::vector<std::string_view> fields;
  std::string_view rest = spec;
  for (auto at = rest.find(':'); at != std::string_view::npos; at = rest.find(':')) {
    fields.push_back(rest.substr(0, at));
    rest.remove_prefix(at + 1);
  }
  fields.push_back(rest);
  if (fields.size() < 2 || fields.size() > 3)
    fail(kOption, spec,
         fmt::format("expected T:FX,FY[:DURATION_S], got {} field(s) between colons",
                     fields.size()));
  const double atS = numbers(kOption, spec, fields[0], 1, "the time T (s)")[0];
  const auto f = numbers(kOption, spec, fields[1], 2, "the force FX,FY (N)");
  const double durationS = fields.size() == 3
                               ? numbers(kOption, spec, fields[2], 1, "the duration (s)")[0]
                               : kDefaultPushDurationS;
  return checked(kOption, spec, atS, {f[0], f[1]}, durationS);
}

Push parseFramePush(std::string_view spec) {
  constexpr std::string_view kOption = "--push";
  const auto v = numbers(kOption, spec, spec, 3, "FRAME,FX,FY (frame, N, N)");
  if (v[0] < 0.0 || v[0] != std::floor(v[0]))
    fail(kOption, spec, "the frame must be a whole number ≥ 0");
  return checked(kOption, spec, v[0] * lola::kCycleS, {v[1], v[2]},
                 kFramePushFrames * lola::kCycleS);
}

Eigen::Vector2d PushSchedule::apply(double midS, double dtS) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (Push& p : pushes_) {
    if (!p.covers(midS)) continue;
    sum += p.forceN;
    p.appliedS += dtS;
  }
  return sum;
}

}  // namespace naokick::physics

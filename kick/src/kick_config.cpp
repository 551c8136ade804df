#include "naokick/kick/kick_config.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string>

#include "naokick/config/yaml_reader.hpp"

namespace naokick::kick {
namespace {

using config::YamlNode;

/// A list of two finite numbers, e.g. `[0.05, 0.02]`; `what` names them in the error.
Eigen::Vector2d pair(const YamlNode& node, const std::string& what) {
  if (!node.node().IsSequence() || node.node().size() != 2) node.fail("is not " + what);
  Eigen::Vector2d v;
  for (std::size_t i = 0; i < 2; ++i) {
    try {
      v[static_cast<Eigen::Index>(i)] = node.node()[i].as<double>();
    } catch (const YAML::Exception&) {
      node.fail(fmt::format("element {} is not a number", i));
    }
    if (!std::isfinite(v[static_cast<Eigen::Index>(i)]))
      node.fail(fmt::format("element {} is not finite", i));
  }
  return v;
}

std::vector<Eigen::Vector2d> contourPoints(const YamlNode& contour) {
  const YamlNode list = contour.child("points_in_right_sole_m");
  if (!list.node().IsSequence()) list.fail("is not a list of [x_m, y_m] points");
  std::vector<Eigen::Vector2d> points;
  for (std::size_t i = 0; i < list.node().size(); ++i) {
    const YAML::Node p = list.node()[i];
    if (!p.IsSequence() || p.size() != 2) {
      list.fail(fmt::format("point {} is not a pair [x_m, y_m]", i));
    }
    Eigen::Vector2d v;
    for (std::size_t j = 0; j < 2; ++j) {
      try {
        v[static_cast<Eigen::Index>(j)] = p[j].as<double>();
      } catch (const YAML::Exception&) {
        list.fail(fmt::format("point {} element {} is not a number", i, j));
      }
    }
    if (!v.allFinite()) list.fail(fmt::format("point {} is not finite", i));
    // The contour is a few centimetres ahead of and beside the ankle: anything else is not metres.
    if (v.x() < -0.05 || v.x() > 0.25 || std::abs(v.y()) > 0.1) {
      list.fail(fmt::format("point {} ({}, {}) is not on a NAO foot's front: not in metres?", i,
                            v.x(), v.y()));
    }
    points.push_back(v);
  }
  return points;
}

}  // namespace

KickConfig loadKickConfig(const std::filesystem::path& file) {
  const YamlNode root = YamlNode::load(file);
  KickConfig c;
  c.ballRadiusM = root.child("ball").number("radius_m", 0.01, 0.2);

  const YamlNode contour = root.child("foot_contour");
  const double degree = contour.number("degree", 1.0, 8.0);
  if (degree != std::floor(degree)) contour.child("degree").fail("is not a whole number");
  c.contourDegree = static_cast<int>(degree);
  c.contourPointsInRightSoleM = contourPoints(contour);
  FootContourFit fit = fitFootContour(c.contourPointsInRightSoleM, c.contourDegree);
  if (!fit.ok()) contour.child("points_in_right_sole_m").fail("cannot be fitted: " + fit.message);
  c.contour = std::move(fit.contour);
  c.contactHeightAboveSoleM = contour.number("contact_height_above_sole_m", 0.0, 0.1);

  const YamlNode path = root.child("kick_path");
  c.startOffsetAlongKUpM = pair(path.child("start_offset_along_k_up_m"), "[along_k_m, up_m]");
  c.endOffsetAlongKUpM = pair(path.child("end_offset_along_k_up_m"), "[along_k_m, up_m]");
  if (c.startOffsetAlongKUpM.x() >= 0.0) {
    path.child("start_offset_along_k_up_m").fail("must start behind the ball (along K < 0)");
  }
  if (c.endOffsetAlongKUpM.x() < 0.0) {
    path.child("end_offset_along_k_up_m").fail("must end at or beyond the contact (along K ≥ 0)");
  }
  c.toContactS = path.number("to_contact_s", 0.02, 2.0);
  c.afterContactS = path.number("after_contact_s", 0.02, 2.0);

  c.goalTargetInsetFraction = root.child("goal").number("target_inset_fraction", 0.0, 0.5);

  const YamlNode phases = root.child("phases");
  c.inclineS = phases.number("incline_s", 0.05, 5.0);
  c.tractionS = phases.number("traction_s", 0.05, 5.0);
  c.wrapUpS = phases.number("wrap_up_s", 0.05, 5.0);

  const YamlNode margins = root.child("margins");
  c.comMarginM = margins.number("com_margin_m", 0.0, 0.05);
  c.footClearanceM = margins.number("foot_clearance_m", 0.0, 0.05);
  c.groundClearanceM = margins.number("ground_clearance_m", 0.0, 0.03);
  return c;
}

}  // namespace naokick::kick

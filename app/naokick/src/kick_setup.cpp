#include "naokick/app/kick_setup.hpp"

#include "naokick/kick/plan_summary.hpp"
#include "naokick/kick/whole_body_kick.hpp"

namespace naokick::app {

PlannedKick planKickRequest(const kick::KickRequest& request, const kick::KickBody& body,
                            const kick::KickConfig& config) {
  kick::KickPlanResult plan = kick::planKick(body, config, request);
  PlannedKick out;
  out.summary = kick::planSummary(request, plan);
  out.text = kick::planText(request, plan);
  if (plan.ok()) out.trajectory = std::move(plan.kick.trajectory);
  return out;
}

}  // namespace naokick::app

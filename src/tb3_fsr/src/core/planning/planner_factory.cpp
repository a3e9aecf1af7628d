#include "tb3_fsr/planning/planner_factory.h"

#include <stdexcept>

#include "tb3_fsr/planning/birrt_planner.h"
#include "tb3_fsr/planning/ompl_planner.h"

namespace tb3_fsr {

const std::vector<std::string>& plannerNames() {
  static const std::vector<std::string> names{"birrt", "ompl_rrtconnect", "ompl_rrtstar", "ompl_prmstar"};
  return names;
}

std::unique_ptr<Planner> makePlanner(const std::string& name, const PlannerParams& params) {
  if (name == "birrt") return std::make_unique<BiRRTPlanner>(params);
  if (name == "ompl_rrtconnect") return std::make_unique<OmplPlanner>(OmplPlanner::Kind::kRRTConnect, params);
  if (name == "ompl_rrtstar") return std::make_unique<OmplPlanner>(OmplPlanner::Kind::kRRTStar, params);
  if (name == "ompl_prmstar") return std::make_unique<OmplPlanner>(OmplPlanner::Kind::kPRMStar, params);
  throw std::invalid_argument("unknown planner '" + name +
                              "' (expected birrt, ompl_rrtconnect, ompl_rrtstar or ompl_prmstar)");
}

}  // namespace tb3_fsr

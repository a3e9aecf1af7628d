// Planners by name: birrt, ompl_rrtconnect, ompl_rrtstar, ompl_prmstar (in tb3_fsr_ompl).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "tb3_fsr/planning/planner.h"

namespace tb3_fsr {

const std::vector<std::string>& plannerNames();
// Throws std::invalid_argument for an unknown name.
std::unique_ptr<Planner> makePlanner(const std::string& name, const PlannerParams& params);

}  // namespace tb3_fsr

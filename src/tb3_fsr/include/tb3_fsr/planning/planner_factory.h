// Planners by name: birrt, ompl_rrtconnect, ompl_rrtstar, ompl_prmstar (in tb3_fsr_ompl), made from one
// configuration that holds the common parameters and each planner's own.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "tb3_fsr/planning/birrt_planner.h"
#include "tb3_fsr/planning/ompl_planner.h"
#include "tb3_fsr/planning/planner.h"

namespace tb3_fsr {

struct PlannerConfig {
  PlannerParams common;
  BiRRTPipelineParams birrt;
  OmplParams ompl;
};

// Empty when every part is valid, else what is wrong.
std::string validate(const PlannerConfig& config);

const std::vector<std::string>& plannerNames();
// Throws std::invalid_argument for an unknown name.
std::unique_ptr<Planner> makePlanner(const std::string& name, const PlannerConfig& config);

}  // namespace tb3_fsr

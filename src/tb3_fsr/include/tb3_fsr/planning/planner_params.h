// The loaders of the planning core's parameter structs, one each, for the planner node (its private
// namespace) and the profiles of the tools (tools/profile.h): the keys of config/planner.yaml. Each reads
// over `base` (a key that is not set keeps its value there) and throws ParamError naming the parameter.
#pragma once

#include "tb3_fsr/common/params.h"
#include "tb3_fsr/planning/costmap.h"
#include "tb3_fsr/planning/planner_factory.h"

namespace tb3_fsr {

CostmapParams loadCostmapParams(const ParamSource& src, CostmapParams base = {});
PlannerParams loadPlannerParams(const ParamSource& src, PlannerParams base = {});
BiRRTPipelineParams loadBiRRTPipelineParams(const ParamSource& src, BiRRTPipelineParams base = {});
OmplParams loadOmplParams(const ParamSource& src, OmplParams base = {});
// The three above.
PlannerConfig loadPlannerConfig(const ParamSource& src, const PlannerConfig& base = {});

}  // namespace tb3_fsr

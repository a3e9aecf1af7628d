#include "tb3_fsr/planning/planner_params.h"

namespace tb3_fsr {

CostmapParams loadCostmapParams(const ParamSource& src, CostmapParams p) {
  p.inflation_radius = nonNegativeParam(src, "inflation_radius", p.inflation_radius);
  p.footprint_radius = nonNegativeParam(src, "footprint_radius", p.footprint_radius);
  p.allow_unknown = boolParam(src, "allow_unknown", p.allow_unknown);
  return p;
}

PlannerParams loadPlannerParams(const ParamSource& src, PlannerParams p) {
  p.time_budget = positiveParam(src, "time_budget", p.time_budget);
  p.seed = seedParam(src, "seed", static_cast<uint32_t>(p.seed));
  requireValid(src, validate(p));
  return p;
}

BiRRTPipelineParams loadBiRRTPipelineParams(const ParamSource& src, BiRRTPipelineParams p) {
  p.trees.tree_size = positiveIntParam(src, "tree_size", p.trees.tree_size);
  p.trees.step = positiveParam(src, "step", p.trees.step);
  p.trees.max_connect_edge = positiveParam(src, "max_connect_edge", p.trees.max_connect_edge);
  p.trees.connections = positiveIntParam(src, "connections", p.trees.connections);
  p.trees.balance = boolParam(src, "balance", p.trees.balance);
  p.trees.local_share = nonNegativeParam(src, "local_share", p.trees.local_share);
  p.trees.local_margin = nonNegativeParam(src, "local_margin", p.trees.local_margin);
  p.roadmap_link_radius = nonNegativeParam(src, "roadmap_link_radius", p.roadmap_link_radius);
  p.roadmap_link_neighbours = nonNegativeIntParam(src, "roadmap_link_neighbours", p.roadmap_link_neighbours);
  p.improve_rounds = nonNegativeIntParam(src, "improve_rounds", p.improve_rounds);
  p.improve_tolerance = nonNegativeParam(src, "improve_tolerance", p.improve_tolerance);
  p.improve_density = nonNegativeParam(src, "improve_density", p.improve_density);
  p.improve_dense_samples =
      nonNegativeIntParam(src, "improve_dense_samples", static_cast<int>(p.improve_dense_samples));
  p.shortcut = boolParam(src, "shortcut", p.shortcut);
  p.shortcut_spacing = nonNegativeParam(src, "shortcut_spacing", p.shortcut_spacing);
  requireValid(src, validate(p));
  return p;
}

OmplParams loadOmplParams(const ParamSource& src, OmplParams p) {
  p.anytime_budget = positiveParam(src, "anytime_budget", p.anytime_budget);
  p.range = positiveParam(src, "ompl_range", p.range);
  requireValid(src, validate(p));
  return p;
}

PlannerConfig loadPlannerConfig(const ParamSource& src, const PlannerConfig& base) {
  return {loadPlannerParams(src, base.common), loadBiRRTPipelineParams(src, base.birrt), loadOmplParams(src, base.ompl)};
}

}  // namespace tb3_fsr

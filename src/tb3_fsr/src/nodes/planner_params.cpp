#include "planner_params.h"

#include "tb3_fsr/ros/params.h"

namespace tb3_fsr {

CostmapParams loadCostmapParams(const ros::NodeHandle& pnh) {
  CostmapParams p;
  p.inflation_radius = nonNegativeParam(pnh, "inflation_radius", p.inflation_radius);
  p.footprint_radius = nonNegativeParam(pnh, "footprint_radius", p.footprint_radius);
  p.allow_unknown = boolParam(pnh, "allow_unknown", p.allow_unknown);
  return p;
}

PlannerParams loadPlannerParams(const ros::NodeHandle& pnh) {
  PlannerParams p;
  p.time_budget = positiveParam(pnh, "time_budget", p.time_budget);
  p.shortcut = boolParam(pnh, "shortcut", p.shortcut);
  p.shortcut_spacing = nonNegativeParam(pnh, "shortcut_spacing", p.shortcut_spacing);
  p.roadmap_link_radius = nonNegativeParam(pnh, "roadmap_link_radius", p.roadmap_link_radius);
  p.anytime_budget = positiveParam(pnh, "anytime_budget", p.anytime_budget);
  p.ompl_range = positiveParam(pnh, "ompl_range", p.ompl_range);
  p.birrt.tree_size = positiveIntParam(pnh, "tree_size", p.birrt.tree_size);
  p.birrt.step = positiveParam(pnh, "step", p.birrt.step);
  p.birrt.max_connect_edge = positiveParam(pnh, "max_connect_edge", p.birrt.max_connect_edge);
  p.birrt.connections = positiveIntParam(pnh, "connections", p.birrt.connections);
  p.birrt.seed = seedParam(pnh, "seed", static_cast<uint32_t>(p.birrt.seed));
  requireValid(pnh, validate(p));
  return p;
}

}  // namespace tb3_fsr

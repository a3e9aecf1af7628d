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
  p.seed = seedParam(pnh, "seed", static_cast<uint32_t>(p.seed));
  requireValid(pnh, validate(p));
  return p;
}

BiRRTPipelineParams loadBiRRTPipelineParams(const ros::NodeHandle& pnh) {
  BiRRTPipelineParams p;
  p.trees.tree_size = positiveIntParam(pnh, "tree_size", p.trees.tree_size);
  p.trees.step = positiveParam(pnh, "step", p.trees.step);
  p.trees.max_connect_edge = positiveParam(pnh, "max_connect_edge", p.trees.max_connect_edge);
  p.trees.connections = positiveIntParam(pnh, "connections", p.trees.connections);
  p.trees.balance = boolParam(pnh, "balance", p.trees.balance);
  p.trees.local_share = nonNegativeParam(pnh, "local_share", p.trees.local_share);
  p.trees.local_margin = nonNegativeParam(pnh, "local_margin", p.trees.local_margin);
  p.roadmap_link_radius = nonNegativeParam(pnh, "roadmap_link_radius", p.roadmap_link_radius);
  p.roadmap_link_neighbours = nonNegativeIntParam(pnh, "roadmap_link_neighbours", p.roadmap_link_neighbours);
  p.improve_rounds = nonNegativeIntParam(pnh, "improve_rounds", p.improve_rounds);
  p.improve_tolerance = nonNegativeParam(pnh, "improve_tolerance", p.improve_tolerance);
  p.improve_density = nonNegativeParam(pnh, "improve_density", p.improve_density);
  p.improve_dense_samples =
      nonNegativeIntParam(pnh, "improve_dense_samples", static_cast<int>(p.improve_dense_samples));
  p.shortcut = boolParam(pnh, "shortcut", p.shortcut);
  p.shortcut_spacing = nonNegativeParam(pnh, "shortcut_spacing", p.shortcut_spacing);
  requireValid(pnh, validate(p));
  return p;
}

ObstacleLayerParams loadObstacleLayerParams(const ros::NodeHandle& pnh) {
  ObstacleLayerParams p;
  p.obstacle_range = positiveParam(pnh, "obstacles/obstacle_range", p.obstacle_range);
  p.raytrace_range = positiveParam(pnh, "obstacles/raytrace_range", p.raytrace_range);
  p.persistence = positiveParam(pnh, "obstacles/persistence", p.persistence);
  p.moving_persistence = positiveParam(pnh, "obstacles/moving_persistence", p.moving_persistence);
  p.moving_window = nonNegativeParam(pnh, "obstacles/moving_window", p.moving_window);
  p.moving_clearance = nonNegativeParam(pnh, "obstacles/moving_clearance", p.moving_clearance);
  p.moving_evidence = positiveIntParam(pnh, "obstacles/moving_evidence", p.moving_evidence);
  p.static_margin = nonNegativeParam(pnh, "obstacles/static_margin", p.static_margin);
  requireValid(pnh, validate(p));
  return p;
}

OmplParams loadOmplParams(const ros::NodeHandle& pnh) {
  OmplParams p;
  p.anytime_budget = positiveParam(pnh, "anytime_budget", p.anytime_budget);
  p.range = positiveParam(pnh, "ompl_range", p.range);
  requireValid(pnh, validate(p));
  return p;
}

PlannerConfig loadPlannerConfig(const ros::NodeHandle& pnh) {
  return {loadPlannerParams(pnh), loadBiRRTPipelineParams(pnh), loadOmplParams(pnh)};
}

}  // namespace tb3_fsr

// The planner node's parameter loaders, one per parameter struct of the planning core, read from the private
// namespace (config/planner.yaml). Throw ParamError naming the parameter.
#pragma once

#include <ros/node_handle.h>

#include "tb3_fsr/obstacles/obstacle_layer.h"
#include "tb3_fsr/planning/costmap.h"
#include "tb3_fsr/planning/planner_factory.h"

namespace tb3_fsr {

CostmapParams loadCostmapParams(const ros::NodeHandle& pnh);
PlannerParams loadPlannerParams(const ros::NodeHandle& pnh);
BiRRTPipelineParams loadBiRRTPipelineParams(const ros::NodeHandle& pnh);
OmplParams loadOmplParams(const ros::NodeHandle& pnh);
// The three above.
PlannerConfig loadPlannerConfig(const ros::NodeHandle& pnh);
// Under obstacles/ (obstacle_range, raytrace_range, persistence, ...).
ObstacleLayerParams loadObstacleLayerParams(const ros::NodeHandle& pnh);

}  // namespace tb3_fsr

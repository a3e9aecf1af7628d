// io_linearization: tracks a reference of point B along /plan with input/output feedback linearization, then
// regulates the goal pose with the posture law. The continuous reference's corners are checked against the
// planner's latched /costmap (every cell a blend touches free: outside the inflation, where the plan lies);
// before a /costmap arrives only the geometric bounds apply. Parameters: config/io_linearization.yaml.
#include <memory>

#include <nav_msgs/OccupancyGrid.h>

#include "controller_node.h"
#include "tb3_fsr/common/caps.h"
#include "tb3_fsr/control/controller_params.h"
#include "tb3_fsr/planning/costmap.h"
#include "tb3_fsr/ros/conversions.h"
#include "tb3_fsr/ros/params.h"

namespace {

// The planner's /costmap as a clearance check of the corner blends. Its cells are already inflated: a costmap
// of it without further inflation blocks exactly the planner's blocked cells.
void useCostmap(tb3_fsr::IoLinearizationController& tracking, const nav_msgs::OccupancyGrid& msg,
                std::size_t max_cells) {
  tb3_fsr::CostmapParams cp;
  cp.inflation_radius = 0.0;
  cp.footprint_radius = 0.0;
  tb3_fsr::OccupancyGrid grid;
  if (const std::string why = tb3_fsr::gridFromMsg(msg, max_cells, grid); !why.empty()) {
    tracking.setClearanceCheck({});
    ROS_ERROR_NAMED("controller", "/costmap rejected (%s): corner blends bounded by geometry only", why.c_str());
    return;
  }
  try {
    auto costmap = std::make_shared<const tb3_fsr::Costmap>(grid, cp);
    tracking.setClearanceCheck(
        [costmap](const tb3_fsr::Point2D& a, const tb3_fsr::Point2D& b) { return costmap->isSegmentFree(a, b); });
    ROS_INFO_NAMED("controller", "corner blends checked against /costmap (%ux%u)", msg.info.width,
                   msg.info.height);
  } catch (const std::invalid_argument& e) {
    tracking.setClearanceCheck({});
    ROS_ERROR_NAMED("controller", "/costmap rejected (%s): corner blends bounded by geometry only", e.what());
  }
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "io_linearization");
  ros::NodeHandle nh, pnh("~");
  ros::Time::waitForValid();  // simulated time: wait for the first /clock
  try {
    const tb3_fsr::RosParams source(pnh);
    const tb3_fsr::PathControllerParams common = tb3_fsr::loadPathControllerParams(source);
    const tb3_fsr::TrackingParams params = tb3_fsr::loadTrackingParams(source, common.limits, common.accel);
    auto controller = std::make_unique<tb3_fsr::IoLinearizationController>(common, params);
    tb3_fsr::IoLinearizationController& tracking = *controller;
    const auto max_cells = static_cast<std::size_t>(
        tb3_fsr::positiveIntParam(pnh, "max_map_cells", static_cast<int>(tb3_fsr::caps::kMaxMapCells)));
    ros::Subscriber costmap_sub;
    if (params.reference == tb3_fsr::ReferenceKind::kContinuous && tb3_fsr::boolParam(pnh, "use_costmap", true))
      costmap_sub = nh.subscribe<nav_msgs::OccupancyGrid>(
          "costmap", 1, [&tracking, max_cells](const nav_msgs::OccupancyGrid::ConstPtr& msg) {
            useCostmap(tracking, *msg, max_cells);
          });
    tb3_fsr::ControllerNode node(nh, pnh, std::move(controller));
    ros::spin();
  } catch (const tb3_fsr::ParamError& e) {
    ROS_FATAL_NAMED("controller", "invalid parameter: %s", e.what());
    return 1;
  }
  return 0;
}

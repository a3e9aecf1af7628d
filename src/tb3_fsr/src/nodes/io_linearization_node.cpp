// io_linearization: tracks a reference of point B along /plan with input/output feedback linearization, then
// regulates the goal pose with the posture law. The continuous reference's corners are checked against the
// planner's latched /costmap (every cell a blend touches free: outside the inflation, where the plan lies);
// before a /costmap arrives only the geometric bounds apply. Parameters: config/io_linearization.yaml.
#include <memory>
#include <stdexcept>

#include <nav_msgs/OccupancyGrid.h>

#include "controller_node.h"
#include "tb3_fsr/control/tracking_controller.h"
#include "tb3_fsr/planning/costmap.h"
#include "tb3_fsr/ros/conversions.h"

namespace {

tb3_fsr::TrackingParams loadTrackingParams(const ros::NodeHandle& pnh) {
  tb3_fsr::TrackingParams p;
  p.gains.k1 = pnh.param("gains/k1", p.gains.k1);
  p.gains.k2 = pnh.param("gains/k2", p.gains.k2);
  p.gains.b = pnh.param("gains/b", p.gains.b);
  const std::string reference = pnh.param<std::string>("reference", tb3_fsr::toString(p.reference));
  if (!tb3_fsr::parseReferenceKind(reference, p.reference))
    throw std::invalid_argument(pnh.resolveName("reference") + " must be continuous or polyline (got '" +
                                reference + "')");
  p.polyline_speed = pnh.param("polyline_speed", p.polyline_speed);
  tb3_fsr::TrajectoryLimits& t = p.trajectory;
  t.max_speed = pnh.param("trajectory/max_speed", t.max_speed);
  t.max_wheel_rim = pnh.param("trajectory/max_wheel_rim", t.max_wheel_rim);
  t.max_acceleration = pnh.param("trajectory/max_acceleration", t.max_acceleration);
  t.max_turn_rate = pnh.param("trajectory/max_turn_rate", t.max_turn_rate);
  t.max_turn_acceleration = pnh.param("trajectory/max_turn_acceleration", t.max_turn_acceleration);
  tb3_fsr::BlendParams& b = p.blend;
  b.max_deviation = pnh.param("blend/max_deviation", b.max_deviation);
  b.min_blend = pnh.param("blend/min_blend", b.min_blend);
  b.max_turn = pnh.param("blend/max_turn_deg", b.max_turn * 180.0 / M_PI) * M_PI / 180.0;
  b.check_spacing = pnh.param("blend/check_spacing", b.check_spacing);
  b.shrink = pnh.param("blend/shrink", b.shrink);
  p.switch_distance = pnh.param("switch_distance", p.switch_distance);
  p.switch_radius = pnh.param("switch_radius", p.switch_radius);
  p.settle_timeout = pnh.param("settle_timeout", p.settle_timeout);
  return p;
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "io_linearization");
  ros::NodeHandle nh, pnh("~");
  ros::Time::waitForValid();  // simulated time: wait for the first /clock
  try {
    const tb3_fsr::PathControllerParams common = tb3_fsr::loadPathControllerParams(pnh);
    const tb3_fsr::TrackingParams params = loadTrackingParams(pnh);
    const std::string error = tb3_fsr::validate(params, common.limits, common.accel);
    if (!error.empty()) throw std::invalid_argument(error);
    auto controller = std::make_unique<tb3_fsr::IoLinearizationController>(common, params);
    tb3_fsr::IoLinearizationController* tracking = controller.get();
    // The /costmap cells are already inflated: a costmap of it without further inflation blocks exactly the
    // planner's blocked cells.
    ros::Subscriber costmap_sub;
    if (params.reference == tb3_fsr::ReferenceKind::kContinuous && pnh.param("use_costmap", true)) {
      costmap_sub = nh.subscribe<nav_msgs::OccupancyGrid>(
          "costmap", 1, [tracking](const nav_msgs::OccupancyGrid::ConstPtr& msg) {
            tb3_fsr::CostmapParams cp;
            cp.inflation_radius = 0.0;
            cp.footprint_radius = 0.0;
            try {
              auto costmap = std::make_shared<const tb3_fsr::Costmap>(tb3_fsr::fromMsg(*msg), cp);
              tracking->setClearanceCheck([costmap](const tb3_fsr::Point2D& a, const tb3_fsr::Point2D& b) {
                return costmap->isSegmentFree(a, b);
              });
              ROS_INFO("io_linearization: corner blends checked against /costmap (%ux%u)", msg->info.width,
                       msg->info.height);
            } catch (const std::invalid_argument& e) {
              tracking->setClearanceCheck({});
              ROS_ERROR("io_linearization: /costmap rejected (%s): corner blends bounded by geometry only",
                        e.what());
            }
          });
    }
    tb3_fsr::ControllerNode node(nh, pnh, std::move(controller));
    ros::spin();
  } catch (const std::invalid_argument& e) {
    ROS_FATAL("io_linearization: invalid parameter: %s", e.what());
    return 1;
  }
  return 0;
}

// posture_regulation: drives /plan vertex by vertex with the book's posture law (waypoint mode), then
// regulates the goal pose. Parameters: config/posture_regulation.yaml.
#include <stdexcept>

#include "controller_node.h"
#include "tb3_fsr/control/waypoint_controller.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "posture_regulation");
  ros::NodeHandle nh, pnh("~");
  ros::Time::waitForValid();  // simulated time: wait for the first /clock
  try {
    const tb3_fsr::PathControllerParams common = tb3_fsr::loadPathControllerParams(pnh);
    tb3_fsr::WaypointParams params;
    params.gains = tb3_fsr::loadPostureGains(pnh, "gains", params.gains);
    params.switch_tolerance = pnh.param("switch_tolerance", params.switch_tolerance);
    params.turn_first = pnh.param("turn_first", params.turn_first);
    const std::string error = tb3_fsr::validate(params);
    if (!error.empty()) throw std::invalid_argument(error);
    tb3_fsr::ControllerNode node(nh, pnh, std::make_unique<tb3_fsr::WaypointPostureController>(common, params));
    ros::spin();
  } catch (const std::invalid_argument& e) {
    ROS_FATAL("posture_regulation: invalid parameter: %s", e.what());
    return 1;
  }
  return 0;
}

// posture_regulation: drives /plan vertex by vertex with the book's posture law (waypoint mode), then
// regulates the goal pose. Parameters: config/posture_regulation.yaml.
#include "controller_node.h"
#include "tb3_fsr/control/controller_params.h"
#include "tb3_fsr/ros/params.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "posture_regulation");
  ros::NodeHandle nh, pnh("~");
  ros::Time::waitForValid();  // simulated time: wait for the first /clock
  try {
    const tb3_fsr::RosParams params(pnh);
    const tb3_fsr::PathControllerParams common = tb3_fsr::loadPathControllerParams(params);
    tb3_fsr::ControllerNode node(
        nh, pnh, std::make_unique<tb3_fsr::WaypointPostureController>(common, tb3_fsr::loadWaypointParams(params)));
    ros::spin();
  } catch (const tb3_fsr::ParamError& e) {
    ROS_FATAL_NAMED("controller", "invalid parameter: %s", e.what());
    return 1;
  }
  return 0;
}

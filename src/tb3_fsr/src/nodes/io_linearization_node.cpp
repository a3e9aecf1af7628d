// io_linearization: tracks a trajectory of point B along /plan with input/output feedback linearization,
// then regulates the goal pose with the posture law. Parameters: config/io_linearization.yaml.
#include "controller_node.h"
#include "controller_params.h"
#include "tb3_fsr/ros/params.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "io_linearization");
  ros::NodeHandle nh, pnh("~");
  ros::Time::waitForValid();  // simulated time: wait for the first /clock
  try {
    const tb3_fsr::PathControllerParams common = tb3_fsr::loadPathControllerParams(pnh);
    tb3_fsr::ControllerNode node(nh, pnh,
                                 std::make_unique<tb3_fsr::IoLinearizationController>(
                                     common, tb3_fsr::loadTrackingParams(pnh, common.limits)));
    ros::spin();
  } catch (const tb3_fsr::ParamError& e) {
    ROS_FATAL_NAMED("controller", "invalid parameter: %s", e.what());
    return 1;
  }
  return 0;
}

// io_linearization: tracks a trajectory of point B along /plan with input/output feedback linearization,
// then regulates the goal pose with the posture law. Parameters: config/io_linearization.yaml.
#include <stdexcept>

#include "controller_node.h"
#include "tb3_fsr/control/tracking_controller.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "io_linearization");
  ros::NodeHandle nh, pnh("~");
  ros::Time::waitForValid();  // simulated time: wait for the first /clock
  try {
    const tb3_fsr::PathControllerParams common = tb3_fsr::loadPathControllerParams(pnh);
    tb3_fsr::TrackingParams params;
    params.gains.k1 = pnh.param("gains/k1", params.gains.k1);
    params.gains.k2 = pnh.param("gains/k2", params.gains.k2);
    params.gains.b = pnh.param("gains/b", params.gains.b);
    params.trajectory.max_speed = pnh.param("trajectory/max_speed", params.trajectory.max_speed);
    params.trajectory.max_acceleration = pnh.param("trajectory/max_acceleration", params.trajectory.max_acceleration);
    params.trajectory.max_turn_rate = pnh.param("trajectory/max_turn_rate", params.trajectory.max_turn_rate);
    params.trajectory.max_turn_acceleration =
        pnh.param("trajectory/max_turn_acceleration", params.trajectory.max_turn_acceleration);
    params.switch_distance = pnh.param("switch_distance", params.switch_distance);
    params.settle_timeout = pnh.param("settle_timeout", params.settle_timeout);
    const std::string error = tb3_fsr::validate(params, common.limits, common.accel);
    if (!error.empty()) throw std::invalid_argument(error);
    tb3_fsr::ControllerNode node(nh, pnh, std::make_unique<tb3_fsr::IoLinearizationController>(common, params));
    ros::spin();
  } catch (const std::invalid_argument& e) {
    ROS_FATAL("io_linearization: invalid parameter: %s", e.what());
    return 1;
  }
  return 0;
}

// rosrun tb3_sim2d sim2d _world:=WORLD.yaml  (parameters: config/sim.yaml, launch/sim2d.launch)
#include <ros/ros.h>

#include <exception>

#include "sim2d_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "sim2d");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  try {
    tb3_sim2d::Sim2dNode node(nh, pnh);
    node.run();
  } catch (const std::exception& e) {
    ROS_FATAL_NAMED("sim2d", "%s", e.what());
    return 1;
  }
  return 0;
}

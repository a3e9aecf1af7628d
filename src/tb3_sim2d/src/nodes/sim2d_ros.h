// The sim2d node: parameters and topics around tb3_sim2d::Simulator (see docs/architecture.md for the
// topics and frames). It owns the step loop: one step, then everything of that step is published with the
// step's stamp, and /clock advances by exactly one step.
#pragma once

#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/Twist.h>
#include <ros/ros.h>
#include <std_srvs/Empty.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>

#include <memory>
#include <string>

#include "tb3_sim2d/simulator.h"
#include "tb3_sim2d/step_pacer.h"

namespace tb3_sim2d {

class Sim2dNode {
 public:
  // Throws tb3_fsr::ParamError, a load error or std::invalid_argument with a clear message for bad parameters
  // or worlds.
  Sim2dNode(ros::NodeHandle& nh, ros::NodeHandle& pnh);

  // Steps until shutdown (or until max_steps steps when > 0).
  void run(uint64_t max_steps = 0);

 private:
  struct Frames {
    std::string map = "map", odom = "odom", base = "base_footprint", base_link = "base_link",
                laser = "base_scan";
  };

  void onCommand(const geometry_msgs::Twist& msg);
  void onInitialPose(const geometry_msgs::PoseWithCovarianceStamped& msg);
  bool onReset(std_srvs::Empty::Request&, std_srvs::Empty::Response&);

  ros::Time stamp() const;
  void publishStatic();
  void publishWorld();
  void publishStep(bool scan_due);

  std::unique_ptr<Simulator> sim_;
  Frames frames_;
  bool publish_map_odom_ = true;
  bool publish_clock_ = false;
  double real_time_factor_ = 1.0;
  ros::Time time_offset_;  // stamp of simulated time 0 (0 with use_sim_time, the wall start otherwise)
  double base_link_height_ = 0.010;
  double laser_height_ = 0.172;
  uint64_t steps_per_marker_ = 10;

  ros::Publisher odom_pub_, truth_pub_, scan_pub_, collision_pub_, clock_pub_, marker_pub_, world_pub_;
  ros::Subscriber cmd_sub_, initial_pose_sub_;
  ros::ServiceServer reset_srv_;
  tf2_ros::TransformBroadcaster tf_;
  tf2_ros::StaticTransformBroadcaster static_tf_;
};

}  // namespace tb3_sim2d

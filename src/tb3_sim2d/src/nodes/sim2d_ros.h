// The sim2d node: parameters and topics around tb3_sim2d::Simulator (see docs/architecture.md for the
// topics and frames). It owns the step loop: one step, then everything of that step is published with the
// step's stamp, and /clock advances by exactly one step. With ~lockstep_nodes (simulated time) it runs in
// lockstep (tb3_sim2d/lockstep.h): each step waits for those nodes' answers, at most lockstep_timeout; at
// real_time_factor 0 that is as fast as they answer, at a factor > 0 the pacing applies as well.
#pragma once

#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/Twist.h>
#include <ros/ros.h>
#include <std_msgs/Header.h>
#include <std_srvs/Empty.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>

#include <limits>
#include <memory>
#include <string>

#include "tb3_sim2d/lockstep.h"
#include "tb3_sim2d/primitive_world.h"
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

  void onCommand(const ros::MessageEvent<const geometry_msgs::Twist>& event);
  void onLockstepAnswer(const ros::MessageEvent<const std_msgs::Header>& event);
  // Lockstep: processes callbacks until every node answered the step just published, or the timeout.
  void waitForLockstep();
  void onInitialPose(const geometry_msgs::PoseWithCovarianceStamped& msg);
  bool onReset(std_srvs::Empty::Request&, std_srvs::Empty::Response&);

  ros::Time stamp() const;
  void publishStatic();
  void publishWorld();
  void publishStep(bool scan_due);
  void publishContact();
  void publishMovers();

  std::unique_ptr<Simulator> sim_;
  std::shared_ptr<const PrimitiveWorld> shapes_;  // the world's shapes, drawn on /sim/world
  Frames frames_;
  bool publish_map_odom_ = true;
  bool publish_clock_ = false;
  double real_time_factor_ = 1.0;
  ros::Time time_offset_;  // stamp of simulated time 0 (0 with use_sim_time, the wall start otherwise)
  double base_link_height_ = 0.010;
  double laser_height_ = 0.172;
  uint64_t steps_per_marker_ = 10;
  std::unique_ptr<LockstepBarrier> lockstep_;  // null unless in lockstep
  double lockstep_timeout_ = 0.1;              // wall s per step

  ros::Publisher odom_pub_, truth_pub_, scan_pub_, collision_pub_, clock_pub_, marker_pub_, world_pub_, contact_pub_,
      movers_pub_, clearance_pub_;
  double least_clearance_ = std::numeric_limits<double>::infinity();
  Contact last_contact_;
  bool contact_published_ = false;
  ros::Subscriber cmd_sub_, initial_pose_sub_, lockstep_sub_;
  ros::ServiceServer reset_srv_;
  tf2_ros::TransformBroadcaster tf_;
  tf2_ros::StaticTransformBroadcaster static_tf_;
};

}  // namespace tb3_sim2d

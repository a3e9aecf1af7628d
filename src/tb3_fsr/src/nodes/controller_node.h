// The ROS front end both controller nodes share (nodes only; the control itself is the ROS-free
// tb3_fsr_control library). Subscribes /plan (or, with ~navigator true, the navigator's /navigator/plan, whose
// goal id it echoes in its status) and /odom, reads the pose from tf global_frame -> base_frame,
// runs the controller on a ROS-time timer (simulated time when use_sim_time is set), publishes /cmd_vel while
// driving, /controller/reference every step and /controller/status on every change and at status_rate.
// Safety: no pose update for pose_timeout -> zero commands and a warning; NaN anywhere -> zero command and an
// error; /cmd_vel never carries a NaN. A plan in another frame, of more than max_plan_poses poses, or with a
// pose that poseFromMsg refuses (position not finite, quaternion that is no rotation) ends in FAILED with the
// reason and stops the robot.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include "tb3_fsr/GoalPlan.h"
#include "tb3_fsr/control/path_controller.h"

namespace tb3_fsr {

class ControllerNode {
 public:
  // Reads the node's own parameters (frames, rates, pose_timeout); throws ParamError.
  ControllerNode(ros::NodeHandle& nh, ros::NodeHandle& pnh, std::unique_ptr<PathController> controller);

 private:
  void onGoalPlan(const GoalPlan::ConstPtr& msg);
  // A plan for goal `goal_id` (empty: a bare /plan).
  void onPlan(const nav_msgs::Path& msg, const std::string& goal_id);
  void onOdom(const nav_msgs::Odometry::ConstPtr& msg);
  void onTimer(const ros::TimerEvent& event);
  // The plan's poses: empty when it may run, else why not.
  std::string planFromMsg(const nav_msgs::Path& msg, std::vector<Pose2D>& plan) const;
  // The pose at `now`: tf's latest, advanced by the odometry twist over the tf age. False with a reason when
  // none is fresh.
  bool currentPose(const ros::Time& now, Pose2D& pose, std::string& reason);
  void startPlan(const Pose2D& pose, const ros::Time& now);
  void publishCommand(const Twist2D& command);
  void publishReference(const ControlOutput& out, const ros::Time& now);
  void publishStatus(const ros::Time& now);

  std::unique_ptr<PathController> controller_;
  std::string global_frame_, base_frame_;
  double pose_timeout_ = 0.5;
  std::size_t max_plan_poses_ = 0;
  ros::Duration status_period_;

  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  ros::Subscriber plan_sub_, odom_sub_;
  ros::Publisher cmd_pub_, reference_pub_, status_pub_;
  ros::Timer timer_;

  std::optional<std::vector<Pose2D>> pending_plan_;  // checked, waits for a pose
  ros::Time plan_stamp_;
  std::string goal_id_;
  bool have_plan_ = false;
  nav_msgs::Odometry::ConstPtr odom_;
  ros::Time last_status_;
  bool stale_ = false;
};

}  // namespace tb3_fsr

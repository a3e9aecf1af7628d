// The ROS front end both controller nodes share (nodes only; the control itself is the ROS-free
// tb3_fsr_control library). Subscribes /plan (or, with ~navigator true, the navigator's /navigator/plan, whose
// goal id it echoes in its status) and /odom and runs one control step per /odom message: the
// control pose is the latest tf global_frame -> odom composed with that message's pose, at that message's
// stamp (never extrapolated to now()), with its twist as the measured velocity. Publishes /cmd_vel while
// driving, /controller/reference every step, /controller/status on every change and at status_rate, and
// answers every /odom on /sim/lockstep_ack (std_msgs/Header: the message's stamp, frame_id "cmd_vel", seq the
// number of /cmd_vel messages sent so far; tb3_sim2d/lockstep.h) so a simulator at rate 0 can wait for it.
// Safety: no /odom for odom_timeout of wall time (at least 5 odometry periods) while driving -> one zero
// command and FAILED "no odometry for N s" (a wall-clock timer: with use_sim_time ROS timers stop with the
// simulator's /clock); no global_frame -> odom transform -> zero commands and a warning; NaN anywhere -> zero
// command and an error; /cmd_vel never carries a NaN. A plan in another frame, of more than max_plan_poses
// poses, or with a pose that poseFromMsg refuses (position not finite, quaternion that is no rotation) ends in
// FAILED with the reason and stops the robot.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <std_msgs/Header.h>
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
  // The plan's poses: empty when it may run, else why not.
  std::string planFromMsg(const nav_msgs::Path& msg, std::vector<Pose2D>& plan) const;
  void onStatusTimer(const ros::TimerEvent& event);
  void onWatchdog(const ros::WallTimerEvent& event);
  // The control pose of an /odom message: latest global_frame -> odom composed with its pose. False with a
  // reason when the transform is missing.
  bool controlPose(const nav_msgs::Odometry& odom, Pose2D& pose, std::string& reason);
  void control(const Pose2D& pose, const Twist2D& velocity, const ros::Time& stamp);
  void startPlan(const Pose2D& pose, const ros::Time& now);
  void publishCommand(const Twist2D& command);
  void publishOutput(const ControlOutput& out, const ros::Time& stamp);
  // The controller's clock: seconds since the current plan started.
  double controllerTime(const ros::Time& stamp) const;
  void publishReference(const ControlOutput& out, const ros::Time& now);
  void publishStatus(const ros::Time& now);

  std::unique_ptr<PathController> controller_;
  std::string global_frame_, base_frame_;
  double odom_timeout_ = 0.5;  // wall s, at least
  std::size_t max_plan_poses_ = 0;
  ros::Duration status_period_;

  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  ros::Subscriber plan_sub_, odom_sub_;
  ros::Publisher cmd_pub_, reference_pub_, status_pub_, ack_pub_;
  ros::Timer status_timer_;
  ros::WallTimer watchdog_;

  std::optional<std::vector<Pose2D>> pending_plan_;  // checked, waits for the next /odom
  ros::Time plan_stamp_;
  ros::Time time_origin_;  // stamp at which the current plan started
  std::string goal_id_;
  bool have_plan_ = false;
  ros::Time last_status_;
  bool stale_ = false;         // no global_frame -> odom transform
  uint32_t commands_sent_ = 0; // /cmd_vel messages published (the lockstep answer's seq)
  // The last /odom: its control pose and time, when it arrived (wall) and the smoothed wall period.
  bool have_odom_ = false;
  Pose2D last_pose_;
  ros::Time last_stamp_;
  ros::WallTime last_odom_wall_;
  double odom_wall_period_ = 0.0;
};

}  // namespace tb3_fsr

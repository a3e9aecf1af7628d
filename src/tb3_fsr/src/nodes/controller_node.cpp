#include "controller_node.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <geometry_msgs/Twist.h>

#include "tb3_fsr/ControllerReference.h"
#include "tb3_fsr/ControllerStatus.h"
#include "tb3_fsr/common/caps.h"
#include "tb3_fsr/ros/conversions.h"
#include "tb3_fsr/ros/params.h"

namespace tb3_fsr {

namespace {
constexpr char kLog[] = "controller";  // the logger of both controller nodes (ROS_*_NAMED)
}  // namespace

ControllerNode::ControllerNode(ros::NodeHandle& nh, ros::NodeHandle& pnh,
                               std::unique_ptr<PathController> controller)
    : controller_(std::move(controller)), tf_listener_(tf_buffer_) {
  global_frame_ = stringParam(pnh, "global_frame", "map");
  base_frame_ = stringParam(pnh, "base_frame", "base_footprint");
  odom_timeout_ = positiveParam(pnh, "odom_timeout", odom_timeout_);
  status_period_ = ros::Duration(1.0 / positiveParam(pnh, "status_rate", 2.0));
  max_plan_poses_ =
      static_cast<std::size_t>(positiveIntParam(pnh, "max_plan_poses", static_cast<int>(caps::kMaxPlanPoses)));

  // One message per /odom: queues that hold the seconds a recorder stalls while a simulator runs in lockstep.
  cmd_pub_ = nh.advertise<geometry_msgs::Twist>("cmd_vel", 10000);
  reference_pub_ = nh.advertise<ControllerReference>("controller/reference", 10000);
  status_pub_ = nh.advertise<ControllerStatus>("controller/status", 100, true);
  ack_pub_ = nh.advertise<std_msgs::Header>("sim/lockstep_ack", 100);
  // Under the navigator the plan comes with its goal id; alone (tests, tools) any bare /plan runs.
  if (boolParam(pnh, "navigator", false)) {
    plan_sub_ = nh.subscribe("navigator/plan", 1, &ControllerNode::onGoalPlan, this);
  } else {
    plan_sub_ = nh.subscribe<nav_msgs::Path>(
        "plan", 1, [this](const nav_msgs::Path::ConstPtr& msg) { onPlan(*msg, ""); });
  }
  odom_sub_ = nh.subscribe("odom", 10, &ControllerNode::onOdom, this, ros::TransportHints().tcpNoDelay());
  // Status on ROS time; the odometry watchdog on the wall clock, which runs on when /clock stops.
  status_timer_ = nh.createTimer(status_period_, &ControllerNode::onStatusTimer, this);
  watchdog_ = nh.createWallTimer(ros::WallDuration(0.05), &ControllerNode::onWatchdog, this);
  last_status_ = ros::Time::now();
  publishStatus(last_status_);
  ROS_INFO_NAMED(kLog, "%s controller, one step per /odom, pose from tf %s -> odom and /odom, goal tolerance "
                 "%.4f m / %.2f deg", controller_->name().c_str(), global_frame_.c_str(),
                 controller_->params().goal.position, controller_->params().goal.heading * 180.0 / M_PI);
}

void ControllerNode::onOdom(const nav_msgs::Odometry::ConstPtr& msg) {
  const ros::WallTime wall = ros::WallTime::now();
  if (have_odom_) {
    // Smoothed wall period of /odom: the watchdog allows 5 of them (slow simulations), at least odom_timeout.
    const double period = (wall - last_odom_wall_).toSec();
    odom_wall_period_ = odom_wall_period_ > 0.0 ? 0.9 * odom_wall_period_ + 0.1 * period : period;
  }
  last_odom_wall_ = wall;
  const Twist2D twist{msg->twist.twist.linear.x, msg->twist.twist.angular.z};
  Pose2D pose;
  std::string reason;
  if (!isFinite(twist)) {
    ROS_ERROR_THROTTLE_NAMED(1.0, kLog, "/odom twist is not finite: ignored");
  } else if (!controlPose(*msg, pose, reason)) {
    if (controller_->active()) {
      // Hold the robot; the controller's clocks stop (max_time_gap) until the transform is back.
      if (!stale_) ROS_WARN_NAMED(kLog, "no pose (%s): zero command", reason.c_str());
      stale_ = true;
      publishCommand({});
      controller_->hold();
    } else if (pending_plan_) {
      ROS_WARN_THROTTLE_NAMED(5.0, kLog, "plan waits for a pose (%s)", reason.c_str());
    }
  } else {
    if (stale_) ROS_INFO_NAMED(kLog, "pose is back");
    stale_ = false;
    have_odom_ = true;
    last_pose_ = pose;
    last_stamp_ = msg->header.stamp;
    control(pose, twist, msg->header.stamp);
  }
  // The answer for a simulator in lockstep: this step is done, after commands_sent_ commands.
  std_msgs::Header ack;
  ack.seq = commands_sent_;
  ack.stamp = msg->header.stamp;
  ack.frame_id = "cmd_vel";
  ack_pub_.publish(ack);
}

bool ControllerNode::controlPose(const nav_msgs::Odometry& odom, Pose2D& pose, std::string& reason) {
  const std::string odom_frame = odom.header.frame_id.empty() ? global_frame_ : odom.header.frame_id;
  geometry_msgs::TransformStamped tf;
  try {
    tf = tf_buffer_.lookupTransform(global_frame_, odom_frame, ros::Time(0));
  } catch (const tf2::TransformException& e) {
    reason = e.what();
    return false;
  }
  pose = compose(toPose2D(tf.transform), toPose2D(odom.pose.pose));
  return true;
}

void ControllerNode::control(const Pose2D& pose, const Twist2D& velocity, const ros::Time& stamp) {
  if (pending_plan_) startPlan(pose, stamp);
  const ControlOutput out = controller_->step(pose, velocity, controllerTime(stamp));
  if (out.pose_invalid)
    ROS_ERROR_THROTTLE_NAMED(1.0, kLog, "pose is not finite: zero command");
  publishOutput(out, stamp);
}

double ControllerNode::controllerTime(const ros::Time& stamp) const {
  // Exact integer nanoseconds since the plan started, then seconds: the same step of a plan gets the same
  // time whenever the plan started (absolute stamps in seconds round differently), so runs repeat exactly.
  return (stamp - time_origin_).toSec();
}

void ControllerNode::publishOutput(const ControlOutput& out, const ros::Time& stamp) {
  if (out.publish) publishCommand(out.command);
  if (out.stepped) publishReference(out, stamp);
  if (out.state_changed) {
    ROS_INFO_NAMED(kLog, "%s: %s", toString(out.state), controller_->message().c_str());
    publishStatus(stamp);
  }
}

void ControllerNode::onGoalPlan(const GoalPlan::ConstPtr& msg) { onPlan(msg->path, msg->goal_id); }

void ControllerNode::onPlan(const nav_msgs::Path& msg, const std::string& goal_id) {
  // Each plan runs once: a latched plan seen again (same stamp and goal) is not restarted. Unstamped plans
  // always run.
  if (have_plan_ && !msg.header.stamp.isZero() && msg.header.stamp == plan_stamp_ && goal_id == goal_id_) {
    ROS_DEBUG_NAMED(kLog, "plan stamped %.3f already executed", msg.header.stamp.toSec());
    return;
  }
  have_plan_ = true;
  plan_stamp_ = msg.header.stamp;
  goal_id_ = goal_id;
  pending_plan_.reset();
  const ros::Time now = ros::Time::now();
  std::vector<Pose2D> plan;
  const std::string error = planFromMsg(msg, plan);
  if (!error.empty()) {
    // Whatever ran before stops: FAILED sends one zero command.
    controller_->fail(error);
    ROS_ERROR_NAMED(kLog, "plan rejected: %s", error.c_str());
    publishStatus(now);
    return;
  }
  if (plan.empty()) {
    controller_->setPlan({}, {}, controllerTime(now));
    ROS_INFO_NAMED(kLog, "empty plan: stopping");
    publishStatus(now);
    return;
  }
  // It starts with the next /odom, from that message's pose and stamp.
  pending_plan_ = std::move(plan);
}

std::string ControllerNode::planFromMsg(const nav_msgs::Path& msg, std::vector<Pose2D>& plan) const {
  if (!msg.header.frame_id.empty() && msg.header.frame_id != global_frame_)
    return "plan in frame '" + msg.header.frame_id + "', expected '" + global_frame_ + "'";
  if (msg.poses.size() > max_plan_poses_) {
    return "plan of " + std::to_string(msg.poses.size()) + " poses exceeds max_plan_poses (" +
           std::to_string(max_plan_poses_) + ")";
  }
  plan.resize(msg.poses.size());
  for (std::size_t i = 0; i < msg.poses.size(); ++i) {
    if (const std::string why = poseFromMsg(msg.poses[i].pose, plan[i]); !why.empty())
      return "plan pose " + std::to_string(i) + ": " + why;
  }
  return "";
}

void ControllerNode::startPlan(const Pose2D& pose, const ros::Time& now) {
  const std::vector<Pose2D> plan = std::move(*pending_plan_);
  pending_plan_.reset();
  time_origin_ = now;
  controller_->setPlan(plan, pose, 0.0);
  if (controller_->state() == ControllerState::kFailed) {
    ROS_ERROR_NAMED(kLog, "plan rejected: %s", controller_->message().c_str());
  } else {
    ROS_INFO_NAMED(kLog, "plan of %zu poses to (%.3f, %.3f, %.1f deg); lower bound of the time to goal %.1f s",
             plan.size(), controller_->goal().x, controller_->goal().y,
             controller_->goal().theta * 180.0 / M_PI, controller_->lowerBoundTime());
  }
  publishStatus(now);
}

void ControllerNode::onStatusTimer(const ros::TimerEvent&) {
  const ros::Time now = ros::Time::now();
  if (now - last_status_ >= status_period_) publishStatus(now);
}

void ControllerNode::onWatchdog(const ros::WallTimerEvent&) {
  if (!controller_->active() || !have_odom_) return;
  const double silence = (ros::WallTime::now() - last_odom_wall_).toSec();
  if (silence <= std::max(odom_timeout_, 5.0 * odom_wall_period_)) return;
  char reason[80];
  std::snprintf(reason, sizeof reason, "no odometry for %.2f s", silence);
  ROS_ERROR_NAMED(kLog, "%s: zero command", reason);
  controller_->fail(reason);
  // The step that sends the one zero command (nothing advances: the controller has ended).
  publishOutput(controller_->step(last_pose_, {}, controllerTime(last_stamp_)), ros::Time::now());
}

void ControllerNode::publishCommand(const Twist2D& command) {
  ++commands_sent_;
  geometry_msgs::Twist msg;
  if (isFinite(command)) {
    msg.linear.x = command.v;
    msg.angular.z = command.omega;
  } else {
    ROS_ERROR_NAMED(kLog, "non-finite command replaced by zero");
  }
  cmd_pub_.publish(msg);
}

void ControllerNode::publishReference(const ControlOutput& out, const ros::Time& now) {
  const ControlReference& r = out.reference;
  ControllerReference msg;
  msg.header.stamp = now;
  msg.header.frame_id = global_frame_;
  msg.controller = controller_->name();
  msg.pose = toPose2DMsg(r.pose);
  msg.desired = toPose2DMsg(r.desired);
  msg.b_point = toPointMsg(r.b_point);
  msg.b_reference = toPointMsg(r.b_reference);
  msg.b_reference_velocity.x = r.b_reference_velocity.x;
  msg.b_reference_velocity.y = r.b_reference_velocity.y;
  msg.rho = r.polar.rho;
  msg.gamma = r.polar.gamma;
  msg.delta = r.polar.delta;
  msg.position_error = r.position_error;
  msg.heading_error = r.heading_error;
  msg.b_error = r.b_error;
  msg.command.linear.x = out.command.v;
  msg.command.angular.z = out.command.omega;
  msg.limited = out.limited;
  reference_pub_.publish(msg);
}

void ControllerNode::publishStatus(const ros::Time& now) {
  ControllerStatus msg;
  msg.header.stamp = now;
  msg.header.frame_id = global_frame_;
  msg.controller = controller_->name();
  msg.state = static_cast<uint8_t>(controller_->state());
  msg.plan_stamp = plan_stamp_;
  msg.waypoint_index = controller_->waypointIndex();
  msg.position_error = controller_->goalPositionError();
  msg.heading_error = controller_->goalHeadingError();
  msg.steps = controller_->steps();
  msg.limited_steps = controller_->limitedSteps();
  msg.lower_bound_time = controller_->lowerBoundTime();
  msg.message = controller_->message();
  msg.goal_id = goal_id_;
  status_pub_.publish(msg);
  last_status_ = now;
}

}  // namespace tb3_fsr

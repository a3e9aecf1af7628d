#include "controller_node.h"

#include <cmath>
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
  pose_timeout_ = positiveParam(pnh, "pose_timeout", 0.5);
  status_period_ = ros::Duration(1.0 / positiveParam(pnh, "status_rate", 2.0));
  const double rate = positiveParam(pnh, "rate", 100.0);
  max_plan_poses_ =
      static_cast<std::size_t>(positiveIntParam(pnh, "max_plan_poses", static_cast<int>(caps::kMaxPlanPoses)));

  cmd_pub_ = nh.advertise<geometry_msgs::Twist>("cmd_vel", 10);
  reference_pub_ = nh.advertise<ControllerReference>("controller/reference", 100);
  status_pub_ = nh.advertise<ControllerStatus>("controller/status", 10, true);
  // Under the navigator the plan comes with its goal id; alone (tests, tools) any bare /plan runs.
  if (boolParam(pnh, "navigator", false)) {
    plan_sub_ = nh.subscribe("navigator/plan", 1, &ControllerNode::onGoalPlan, this);
  } else {
    plan_sub_ = nh.subscribe<nav_msgs::Path>(
        "plan", 1, [this](const nav_msgs::Path::ConstPtr& msg) { onPlan(*msg, ""); });
  }
  odom_sub_ = nh.subscribe("odom", 10, &ControllerNode::onOdom, this);
  // A ROS-time timer: with use_sim_time it follows /clock, however fast the simulator runs.
  timer_ = nh.createTimer(ros::Duration(1.0 / rate), &ControllerNode::onTimer, this);
  last_status_ = ros::Time::now();
  publishStatus(last_status_);
  ROS_INFO_NAMED(kLog, "%s controller at %.0f Hz, pose from tf %s -> %s, goal tolerance %.4f m / %.2f deg",
                 controller_->name().c_str(), rate, global_frame_.c_str(), base_frame_.c_str(),
                 controller_->params().goal.position, controller_->params().goal.heading * 180.0 / M_PI);
}

void ControllerNode::onOdom(const nav_msgs::Odometry::ConstPtr& msg) {
  const Twist2D twist{msg->twist.twist.linear.x, msg->twist.twist.angular.z};
  if (!isFinite(twist)) {
    ROS_ERROR_THROTTLE_NAMED(1.0, kLog, "/odom twist is not finite: ignored");
    return;
  }
  odom_ = msg;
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
    controller_->setPlan({}, {}, now.toSec());
    ROS_INFO_NAMED(kLog, "empty plan: stopping");
    publishStatus(now);
    return;
  }
  pending_plan_ = std::move(plan);
  Pose2D pose;
  std::string reason;
  if (currentPose(now, pose, reason)) {
    startPlan(pose, now);
  } else {
    ROS_WARN_NAMED(kLog, "plan of %zu poses waits for a pose (%s)", msg.poses.size(), reason.c_str());
  }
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
  controller_->setPlan(plan, pose, now.toSec());
  if (controller_->state() == ControllerState::kFailed) {
    ROS_ERROR_NAMED(kLog, "plan rejected: %s", controller_->message().c_str());
  } else {
    ROS_INFO_NAMED(kLog, "plan of %zu poses to (%.3f, %.3f, %.1f deg); lower bound of the time to goal %.1f s",
                   plan.size(), controller_->goal().x, controller_->goal().y,
                   controller_->goal().theta * 180.0 / M_PI, controller_->lowerBoundTime());
  }
  publishStatus(now);
}

bool ControllerNode::currentPose(const ros::Time& now, Pose2D& pose, std::string& reason) {
  geometry_msgs::TransformStamped tf;
  try {
    tf = tf_buffer_.lookupTransform(global_frame_, base_frame_, ros::Time(0));
  } catch (const tf2::TransformException& e) {
    reason = e.what();
    return false;
  }
  const double age = (now - tf.header.stamp).toSec();
  if (age > pose_timeout_) {
    reason = "no pose update for " + std::to_string(age) + " s";
    return false;
  }
  pose = toPose2D(tf.transform);
  // Compensate the age of the pose with the measured twist (exact arc), when the odometry is fresh too.
  if (odom_ && age > 0.0 && (now - odom_->header.stamp).toSec() <= pose_timeout_)
    pose = integrateArc(pose, {odom_->twist.twist.linear.x, odom_->twist.twist.angular.z}, age);
  return true;
}

void ControllerNode::onTimer(const ros::TimerEvent&) {
  const ros::Time now = ros::Time::now();
  Pose2D pose;
  std::string reason;
  const bool have_pose = currentPose(now, pose, reason);
  if (pending_plan_ && have_pose) startPlan(pose, now);

  if (controller_->active() && !have_pose) {
    // Hold the robot; the controller's clocks stop (max_time_gap) until the pose is back.
    if (!stale_)
      ROS_WARN_NAMED(kLog, "%s: zero command", reason.c_str());
    else
      ROS_WARN_THROTTLE_NAMED(5.0, kLog, "still no pose (%s)", reason.c_str());
    stale_ = true;
    publishCommand({});
  } else {
    if (stale_ && have_pose) ROS_INFO_NAMED(kLog, "pose is back");
    stale_ = false;
    const ControlOutput out = controller_->step(pose, now.toSec());
    if (out.pose_invalid)
      ROS_ERROR_THROTTLE_NAMED(1.0, kLog, "pose is not finite: zero command");
    if (out.publish) publishCommand(out.command);
    if (out.stepped) publishReference(out, now);
    if (out.state_changed) {
      ROS_INFO_NAMED(kLog, "%s: %s", toString(out.state), controller_->message().c_str());
      publishStatus(now);
      return;
    }
  }
  if (now - last_status_ >= status_period_) publishStatus(now);
}

void ControllerNode::publishCommand(const Twist2D& command) {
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
  msg.goal_id = goal_id_;
  msg.plan_stamp = plan_stamp_;
  msg.waypoint_index = controller_->waypointIndex();
  msg.position_error = controller_->goalPositionError();
  msg.heading_error = controller_->goalHeadingError();
  msg.steps = controller_->steps();
  msg.limited_steps = controller_->limitedSteps();
  msg.lower_bound_time = controller_->lowerBoundTime();
  msg.message = controller_->message();
  status_pub_.publish(msg);
  last_status_ = now;
}

}  // namespace tb3_fsr

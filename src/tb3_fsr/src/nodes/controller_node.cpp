#include "controller_node.h"

#include <cmath>
#include <stdexcept>

#include <geometry_msgs/Twist.h>

#include "tb3_fsr/ControllerReference.h"
#include "tb3_fsr/ControllerStatus.h"
#include "tb3_fsr/ros/conversions.h"

namespace tb3_fsr {

namespace {

double positiveParam(const ros::NodeHandle& nh, const std::string& name, double fallback) {
  const double value = nh.param(name, fallback);
  if (!std::isfinite(value) || value <= 0.0)
    throw std::invalid_argument(nh.resolveName(name) + " must be finite and > 0 (got " + std::to_string(value) + ")");
  return value;
}

}  // namespace

PostureGains loadPostureGains(const ros::NodeHandle& pnh, const std::string& ns, const PostureGains& d) {
  return {positiveParam(pnh, ns + "/k1", d.k1), positiveParam(pnh, ns + "/k2", d.k2),
          positiveParam(pnh, ns + "/k3", d.k3)};
}

PathControllerParams loadPathControllerParams(const ros::NodeHandle& pnh) {
  PathControllerParams p;
  p.final_gains = loadPostureGains(pnh, "final_gains", p.final_gains);
  p.goal.position = positiveParam(pnh, "goal_tolerance/position", p.goal.position);
  p.goal.heading = positiveParam(pnh, "goal_tolerance/heading_deg", p.goal.heading * 180.0 / M_PI) * M_PI / 180.0;
  p.turn_gain = positiveParam(pnh, "turn_gain", p.turn_gain);
  p.turn_tolerance = positiveParam(pnh, "turn_tolerance_deg", p.turn_tolerance * 180.0 / M_PI) * M_PI / 180.0;
  p.final_approach_timeout = positiveParam(pnh, "final_approach_timeout", p.final_approach_timeout);
  p.max_time_gap = positiveParam(pnh, "max_time_gap", p.max_time_gap);
  // The robot's limits: config/burger.yaml loaded under ~robot/ (defaults: the Burger constants).
  p.limits.max_linear = positiveParam(pnh, "robot/max_linear", p.limits.max_linear);
  p.limits.max_angular = positiveParam(pnh, "robot/max_angular", p.limits.max_angular);
  p.limits.max_wheel_rim = positiveParam(pnh, "robot/max_wheel_rim", p.limits.max_wheel_rim);
  p.limits.half_wheel_separation =
      positiveParam(pnh, "robot/wheel_separation", 2.0 * p.limits.half_wheel_separation) / 2.0;
  const std::string error = validate(p);
  if (!error.empty()) throw std::invalid_argument(error);
  return p;
}

ControllerNode::ControllerNode(ros::NodeHandle& nh, ros::NodeHandle& pnh,
                               std::unique_ptr<PathController> controller)
    : controller_(std::move(controller)), tf_listener_(tf_buffer_) {
  global_frame_ = pnh.param<std::string>("global_frame", "map");
  base_frame_ = pnh.param<std::string>("base_frame", "base_footprint");
  pose_timeout_ = positiveParam(pnh, "pose_timeout", 0.5);
  status_period_ = ros::Duration(1.0 / positiveParam(pnh, "status_rate", 2.0));
  const double rate = positiveParam(pnh, "rate", 100.0);

  cmd_pub_ = nh.advertise<geometry_msgs::Twist>("cmd_vel", 10);
  reference_pub_ = nh.advertise<ControllerReference>("controller/reference", 100);
  status_pub_ = nh.advertise<ControllerStatus>("controller/status", 10, true);
  plan_sub_ = nh.subscribe("plan", 1, &ControllerNode::onPlan, this);
  odom_sub_ = nh.subscribe("odom", 10, &ControllerNode::onOdom, this);
  // A ROS-time timer: with use_sim_time it follows /clock, however fast the simulator runs.
  timer_ = nh.createTimer(ros::Duration(1.0 / rate), &ControllerNode::onTimer, this);
  last_status_ = ros::Time::now();
  publishStatus(last_status_);
  ROS_INFO("%s: %s controller at %.0f Hz, pose from tf %s -> %s, goal tolerance %.4f m / %.2f deg",
           ros::this_node::getName().c_str(), controller_->name().c_str(), rate, global_frame_.c_str(),
           base_frame_.c_str(), controller_->params().goal.position,
           controller_->params().goal.heading * 180.0 / M_PI);
}

void ControllerNode::onOdom(const nav_msgs::Odometry::ConstPtr& msg) {
  const Twist2D twist{msg->twist.twist.linear.x, msg->twist.twist.angular.z};
  if (!isFinite(twist)) {
    ROS_ERROR_THROTTLE(1.0, "%s: /odom twist is not finite: ignored", ros::this_node::getName().c_str());
    return;
  }
  odom_ = msg;
}

void ControllerNode::onPlan(const nav_msgs::Path::ConstPtr& msg) {
  // Each plan runs once: a latched plan seen again (same stamp) is not restarted. Unstamped plans always run.
  if (have_plan_ && !msg->header.stamp.isZero() && msg->header.stamp == plan_stamp_) {
    ROS_DEBUG("%s: plan stamped %.3f already executed", ros::this_node::getName().c_str(),
              msg->header.stamp.toSec());
    return;
  }
  have_plan_ = true;
  plan_stamp_ = msg->header.stamp;
  pending_plan_ = msg;
  const ros::Time now = ros::Time::now();
  if (!msg->header.frame_id.empty() && msg->header.frame_id != global_frame_) {
    pending_plan_.reset();
    controller_->fail("plan in frame '" + msg->header.frame_id + "', expected '" + global_frame_ + "'");
    ROS_ERROR("%s: %s", ros::this_node::getName().c_str(), controller_->message().c_str());
    publishStatus(now);
    return;
  }
  if (msg->poses.empty()) {
    pending_plan_.reset();
    controller_->setPlan({}, {}, now.toSec());
    ROS_INFO("%s: empty plan: stopping", ros::this_node::getName().c_str());
    publishStatus(now);
    return;
  }
  Pose2D pose;
  std::string reason;
  if (currentPose(now, pose, reason)) {
    startPlan(pose, now);
  } else {
    ROS_WARN("%s: plan of %zu poses waits for a pose (%s)", ros::this_node::getName().c_str(), msg->poses.size(),
             reason.c_str());
  }
}

void ControllerNode::startPlan(const Pose2D& pose, const ros::Time& now) {
  std::vector<Pose2D> plan;
  for (const auto& p : pending_plan_->poses) plan.push_back(toPose2D(p.pose));
  pending_plan_.reset();
  controller_->setPlan(plan, pose, now.toSec());
  if (controller_->state() == ControllerState::kFailed) {
    ROS_ERROR("%s: plan rejected: %s", ros::this_node::getName().c_str(), controller_->message().c_str());
  } else {
    ROS_INFO("%s: plan of %zu poses to (%.3f, %.3f, %.1f deg); lower bound of the time to goal %.1f s",
             ros::this_node::getName().c_str(), plan.size(), controller_->goal().x, controller_->goal().y,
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
      ROS_WARN("%s: %s: zero command", ros::this_node::getName().c_str(), reason.c_str());
    else
      ROS_WARN_THROTTLE(5.0, "%s: still no pose (%s)", ros::this_node::getName().c_str(), reason.c_str());
    stale_ = true;
    publishCommand({});
  } else {
    if (stale_ && have_pose) ROS_INFO("%s: pose is back", ros::this_node::getName().c_str());
    stale_ = false;
    const ControlOutput out = controller_->step(pose, odom_ ? Twist2D{odom_->twist.twist.linear.x, odom_->twist.twist.angular.z} : Twist2D{}, now.toSec());
    if (out.pose_invalid)
      ROS_ERROR_THROTTLE(1.0, "%s: pose is not finite: zero command", ros::this_node::getName().c_str());
    if (out.publish) publishCommand(out.command);
    if (out.stepped) publishReference(out, now);
    if (out.state_changed) {
      ROS_INFO("%s: %s: %s", ros::this_node::getName().c_str(), toString(out.state), controller_->message().c_str());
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
    ROS_ERROR("%s: non-finite command replaced by zero", ros::this_node::getName().c_str());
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
  status_pub_.publish(msg);
  last_status_ = now;
}

}  // namespace tb3_fsr

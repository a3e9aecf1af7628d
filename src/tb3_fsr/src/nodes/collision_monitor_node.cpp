// collision_monitor: the last guard between the controllers and the robot (tb3_fsr::CollisionMonitor).
//   in:  controller/cmd_vel (the controllers' commands), /scan, /odom, tf odom -> the laser frame
//   out: /cmd_vel (each command as it may be driven), /safety/status (tb3_fsr/SafetyStatus, latched)
// Parameters: config/collision_monitor.yaml; the footprint and the deceleration limit from burger.yaml (robot/).
// Lockstep (a simulator listing it in ~lockstep_nodes): it relays the answers of ~lockstep_upstream (the
// controller) on /sim/lockstep_ack once that node's commands of the step went out on /cmd_vel.
#include <cmath>
#include <deque>
#include <limits>

#include <geometry_msgs/Twist.h>
#include <message_filters/subscriber.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/Header.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/message_filter.h>
#include <tf2_ros/transform_listener.h>

#include "tb3_fsr/SafetyStatus.h"
#include "tb3_fsr/obstacles/collision_monitor.h"
#include "tb3_fsr/ros/conversions.h"
#include "tb3_fsr/ros/params.h"

namespace tb3_fsr {

namespace {

constexpr char kLog[] = "collision_monitor";

CollisionMonitorParams loadParams(const ros::NodeHandle& pnh) {
  CollisionMonitorParams p;
  p.robot_radius = positiveParam(pnh, "robot/radius", p.robot_radius);
  p.max_decel = positiveParam(pnh, "robot/max_linear_accel", p.max_decel);
  p.slow_decel = positiveParam(pnh, "slow_decel", p.slow_decel);
  p.stop_margin = nonNegativeParam(pnh, "stop_margin", p.stop_margin);
  p.reaction_time = nonNegativeParam(pnh, "reaction_time", p.reaction_time);
  p.scan_timeout = positiveParam(pnh, "scan_timeout", p.scan_timeout);
  p.range = positiveParam(pnh, "range", p.range);
  p.min_speed = nonNegativeParam(pnh, "min_speed", p.min_speed);
  p.at_rest = nonNegativeParam(pnh, "at_rest", p.at_rest);
  requireValid(pnh, validate(p));
  return p;
}

}  // namespace

class CollisionMonitorNode {
 public:
  CollisionMonitorNode(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : monitor_(loadParams(pnh)),
        tf_listener_(tf_buffer_),
        scan_sub_(nh, "scan", 5),
        scan_filter_(scan_sub_, tf_buffer_, "", 5, nh) {
    odom_frame_ = stringParam(pnh, "odom_frame", "odom");
    status_period_ = ros::Duration(1.0 / positiveParam(pnh, "status_rate", 2.0));
    upstream_ = stringParam(pnh, "lockstep_upstream", "");
    relay_timeout_ = ros::WallDuration(positiveParam(pnh, "lockstep_relay_timeout", 0.05));
    // Deep queues: a simulator in lockstep may run far ahead of a stalled subscriber in wall time.
    cmd_pub_ = nh.advertise<geometry_msgs::Twist>("cmd_vel", 10000);
    status_pub_ = nh.advertise<SafetyStatus>("safety/status", 100, true);
    cmd_sub_ = nh.subscribe("controller/cmd_vel", 10000, &CollisionMonitorNode::onCommand, this,
                            ros::TransportHints().tcpNoDelay());
    if (!upstream_.empty()) {
      upstream_ = ros::names::resolve(upstream_);
      ack_pub_ = nh.advertise<std_msgs::Header>("sim/lockstep_ack", 100);
      ack_sub_ = nh.subscribe("sim/lockstep_ack", 1000, &CollisionMonitorNode::onLockstepAnswer, this,
                              ros::TransportHints().tcpNoDelay());
      relay_timer_ = nh.createWallTimer(ros::WallDuration(0.01), [this](const ros::WallTimerEvent&) { forgetLost(); });
    }
    // A scan waits in the filter, not in its callback, for odom -> laser at its stamp: a blocking lookup held
    // the callback queue, so a simulator in lockstep stepped on without this node's answer.
    scan_filter_.setTargetFrame(odom_frame_);
    scan_filter_.registerCallback(&CollisionMonitorNode::onScan, this);
    odom_sub_ = nh.subscribe("odom", 10, &CollisionMonitorNode::onOdom, this, ros::TransportHints().tcpNoDelay());
    timer_ = nh.createTimer(status_period_, [this](const ros::TimerEvent&) { publishStatus(); });
    publishStatus();
    const CollisionMonitorParams& p = monitor_.params();
    ROS_INFO_NAMED(kLog, "footprint %.3f m, deceleration %.2f m/s^2 (stop zone) / %.2f (slow-down zone), margin %.3f m, "
                   "reaction %.2f s, scan timeout %.2f s", p.robot_radius, p.max_decel, p.slow_decel, p.stop_margin,
                   p.reaction_time, p.scan_timeout);
  }

 private:
  void onScan(const sensor_msgs::LaserScan::ConstPtr& msg) {
    const sensor_msgs::LaserScan& scan = *msg;
    geometry_msgs::TransformStamped tf;
    try {
      tf = tf_buffer_.lookupTransform(odom_frame_, scan.header.frame_id, scan.header.stamp);
    } catch (const tf2::TransformException& e) {
      ROS_WARN_THROTTLE_NAMED(1.0, kLog, "scan ignored: no transform %s -> %s: %s", odom_frame_.c_str(),
                              scan.header.frame_id.c_str(), e.what());
      return;
    }
    const Pose2D sensor = toPose2D(tf.transform);
    std::vector<Point2D> returns;
    returns.reserve(scan.ranges.size());
    for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
      double r = scan.ranges[i];
      if (std::isnan(r) || r > scan.range_max) continue;  // no return within range
      if (r < scan.range_min) r = scan.range_min;          // -inf: something closer than the sensor can tell
      const double a = sensor.theta + scan.angle_min + static_cast<double>(i) * scan.angle_increment;
      returns.push_back({sensor.x + r * std::cos(a), sensor.y + r * std::sin(a)});
    }
    monitor_.setScan(std::move(returns), scan.header.stamp.toSec());
  }

  void onOdom(const nav_msgs::Odometry& msg) {
    pose_ = toPose2D(msg.pose.pose);
    speed_ = msg.twist.twist.linear.x;
    have_odom_ = isFinite(pose_) && std::isfinite(speed_);
  }

  void onCommand(const ros::MessageEvent<const geometry_msgs::Twist>& event) {
    const geometry_msgs::Twist& msg = *event.getConstMessage();
    const ros::Time now = ros::Time::now();
    SafetyDecision d;
    if (!have_odom_) {
      d.state = SafetyState::kStopped;
      d.reason = "no odometry yet";
    } else {
      d = monitor_.filter({msg.linear.x, msg.angular.z}, pose_, speed_, now.toSec());
    }
    geometry_msgs::Twist out;
    out.linear.x = d.command.v;
    out.angular.z = d.command.omega;
    cmd_pub_.publish(out);
    ++sent_;
    if (event.getPublisherName() == upstream_) ++from_upstream_;
    relayAnswers();
    const bool changed = d.state != last_.state;
    if (d.state == SafetyState::kStopped && last_.state != SafetyState::kStopped) ++stops_;
    if (changed && d.state != SafetyState::kClear)
      ROS_WARN_THROTTLE_NAMED(0.5, kLog, "%s: %s", toString(d.state), d.reason.c_str());
    last_ = d;
    if (changed) publishStatus();
  }

  // The upstream node answered a step after sending `seq` commands in all.
  void onLockstepAnswer(const ros::MessageEvent<const std_msgs::Header>& event) {
    if (event.getPublisherName() != upstream_) return;
    const std_msgs::Header& h = *event.getConstMessage();
    answers_.push_back({h.stamp, h.frame_id == "cmd_vel" ? h.seq : 0, ros::WallTime::now()});
    relayAnswers();
  }

  // Commands that upstream sent before this node's subscription was connected never arrive: an answer that
  // waited relay_timeout for them counts them lost, instead of holding this and every later step. (One that
  // only came that late lets one later answer through before its command: a step of latency, not a stall.)
  void forgetLost() {
    if (answers_.empty() || ros::WallTime::now() - answers_.front().received < relay_timeout_) return;
    const uint32_t missing = answers_.front().promised - (from_upstream_ + lost_);
    ROS_WARN_NAMED(kLog, "lockstep: %u command(s) of %s never arrived; answering step %.3f s without them", missing,
                   upstream_.c_str(), answers_.front().stamp.toSec());
    lost_ += missing;
    relayAnswers();
  }

  // Answers, in order, every upstream answer whose commands have all gone out, with this node's count.
  void relayAnswers() {
    while (!answers_.empty() && answers_.front().promised <= from_upstream_ + lost_) {
      std_msgs::Header ack;
      ack.stamp = answers_.front().stamp;
      ack.frame_id = "cmd_vel";
      ack.seq = sent_;
      ack_pub_.publish(ack);
      answers_.pop_front();
    }
  }

  void publishStatus() {
    SafetyStatus s;
    s.header.stamp = ros::Time::now();
    s.state = static_cast<uint8_t>(last_.state);
    s.reason = last_.reason;
    s.free_distance = last_.free_distance;
    s.stop_zone = last_.stop_zone;
    s.slow_zone = last_.slow_zone;
    s.speed_limit = last_.speed_limit;
    s.stops = stops_;
    status_pub_.publish(s);
  }

  CollisionMonitor monitor_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  std::string odom_frame_;
  ros::Duration status_period_;
  Pose2D pose_;
  double speed_ = 0.0;
  bool have_odom_ = false;
  SafetyDecision last_;
  uint32_t stops_ = 0;
  struct Answer {
    ros::Time stamp;
    uint32_t promised;
    ros::WallTime received;
  };
  std::string upstream_;        // resolved name of the node whose lockstep answers are relayed; empty: none
  std::deque<Answer> answers_;  // upstream answers waiting for their commands
  uint32_t sent_ = 0;           // commands published on /cmd_vel
  uint32_t from_upstream_ = 0;  // commands received from upstream
  uint32_t lost_ = 0;           // commands upstream sent that never arrived (forgetLost)
  ros::WallDuration relay_timeout_;
  ros::WallTimer relay_timer_;
  ros::Publisher cmd_pub_, status_pub_, ack_pub_;
  ros::Subscriber cmd_sub_, odom_sub_, ack_sub_;
  message_filters::Subscriber<sensor_msgs::LaserScan> scan_sub_;
  tf2_ros::MessageFilter<sensor_msgs::LaserScan> scan_filter_;
  ros::Timer timer_;
};

}  // namespace tb3_fsr

int main(int argc, char** argv) {
  ros::init(argc, argv, "collision_monitor");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  ros::Time::waitForValid();
  try {
    tb3_fsr::CollisionMonitorNode node(nh, pnh);
    ros::spin();
  } catch (const tb3_fsr::ParamError& e) {
    ROS_FATAL_NAMED(tb3_fsr::kLog, "invalid parameter: %s", e.what());
    return 1;
  }
  return 0;
}

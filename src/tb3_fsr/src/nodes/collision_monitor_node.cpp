// collision_monitor: the last guard between the controllers and the robot (tb3_fsr::CollisionMonitor).
//   in:  controller/cmd_vel (the controllers' commands), /scan, /odom, tf odom -> the laser frame
//   out: /cmd_vel (each command as it may be driven), /safety/status (tb3_fsr/SafetyStatus, latched)
// Parameters: config/collision_monitor.yaml; the footprint and the deceleration limit from burger.yaml (robot/).
#include <cmath>
#include <limits>

#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2_ros/buffer.h>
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
  requireValid(pnh, validate(p));
  return p;
}

}  // namespace

class CollisionMonitorNode {
 public:
  CollisionMonitorNode(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : monitor_(loadParams(pnh)), tf_listener_(tf_buffer_) {
    odom_frame_ = stringParam(pnh, "odom_frame", "odom");
    tf_timeout_ = nonNegativeParam(pnh, "tf_timeout", 0.1);
    status_period_ = ros::Duration(1.0 / positiveParam(pnh, "status_rate", 2.0));
    cmd_pub_ = nh.advertise<geometry_msgs::Twist>("cmd_vel", 10);
    status_pub_ = nh.advertise<SafetyStatus>("safety/status", 10, true);
    cmd_sub_ = nh.subscribe("controller/cmd_vel", 10, &CollisionMonitorNode::onCommand, this,
                            ros::TransportHints().tcpNoDelay());
    scan_sub_ = nh.subscribe("scan", 2, &CollisionMonitorNode::onScan, this);
    odom_sub_ = nh.subscribe("odom", 10, &CollisionMonitorNode::onOdom, this, ros::TransportHints().tcpNoDelay());
    timer_ = nh.createTimer(status_period_, [this](const ros::TimerEvent&) { publishStatus(); });
    publishStatus();
    const CollisionMonitorParams& p = monitor_.params();
    ROS_INFO_NAMED(kLog, "footprint %.3f m, deceleration %.2f m/s^2 (stop zone) / %.2f (slow-down zone), margin %.3f m, "
                   "reaction %.2f s, scan timeout %.2f s", p.robot_radius, p.max_decel, p.slow_decel, p.stop_margin,
                   p.reaction_time, p.scan_timeout);
  }

 private:
  void onScan(const sensor_msgs::LaserScan& scan) {
    geometry_msgs::TransformStamped tf;
    try {
      tf = tf_buffer_.lookupTransform(odom_frame_, scan.header.frame_id, scan.header.stamp, ros::Duration(tf_timeout_));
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

  void onCommand(const geometry_msgs::Twist& msg) {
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
    const bool changed = d.state != last_.state;
    if (d.state == SafetyState::kStopped && last_.state != SafetyState::kStopped) ++stops_;
    if (changed && d.state != SafetyState::kClear)
      ROS_WARN_THROTTLE_NAMED(0.5, kLog, "%s: %s", toString(d.state), d.reason.c_str());
    last_ = d;
    if (changed) publishStatus();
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
  double tf_timeout_ = 0.1;
  ros::Duration status_period_;
  Pose2D pose_;
  double speed_ = 0.0;
  bool have_odom_ = false;
  SafetyDecision last_;
  uint32_t stops_ = 0;
  ros::Publisher cmd_pub_, status_pub_;
  ros::Subscriber cmd_sub_, scan_sub_, odom_sub_;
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

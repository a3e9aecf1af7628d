// The localizer node: the ROS side of tb3_fsr::Localizer (core: localization/). Matches every /scan against
// the static /map, with odometry (tf odom -> base_footprint at the scan's stamp: /odom's pose) predicting
// between scans; publishes /localization/pose and /localization/status per scan, and map -> odom on every
// /odom, stamped that message's stamp plus ~transform_tolerance (post-dated as amcl does). Sent at the odometry's
// rate, map -> odom always reaches past the newest odom -> base_footprint, so that tf never has to
// extrapolate a pose between two scans, and a correction is out one odometry message after its scan (without
// /odom for a second, map -> odom goes out with each scan instead). Seeded by ~initial_pose [x, y, yaw] at the
// first scan, and again by every /initialpose (RViz's "2D Pose Estimate").
#include <time.h>

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <message_filters/subscriber.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/message_filter.h>
#include <tf2_ros/transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>

#include "localizer_params.h"
#include "tb3_fsr/LocalizationStatus.h"
#include "tb3_fsr/common/caps.h"
#include "tb3_fsr/localization/localizer.h"
#include "tb3_fsr/ros/conversions.h"
#include "tb3_fsr/ros/params.h"

namespace tb3_fsr {

namespace {

constexpr char kLog[] = "localizer";

double threadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

}  // namespace

class LocalizerNode {
 public:
  LocalizerNode(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : localizer_(loadLocalizerParams(pnh)),
        tf_listener_(tf_buffer_),
        scan_sub_(nh, "scan", 5),
        scan_filter_(scan_sub_, tf_buffer_, "", 5, nh) {
    map_frame_ = stringParam(pnh, "map_frame", "map");
    odom_frame_ = stringParam(pnh, "odom_frame", "odom");
    base_frame_ = stringParam(pnh, "base_frame", "base_footprint");
    transform_tolerance_ = ros::Duration(nonNegativeParam(pnh, "transform_tolerance", 0.1));
    max_beams_ = positiveIntParam(pnh, "max_beams", 360);
    max_map_cells_ =
        static_cast<std::size_t>(positiveIntParam(pnh, "max_map_cells", static_cast<int>(caps::kMaxMapCells)));
    initial_pose_ = loadInitialPose(pnh);

    pose_pub_ = nh.advertise<geometry_msgs::PoseWithCovarianceStamped>("localization/pose", 10);
    status_pub_ = nh.advertise<LocalizationStatus>("localization/status", 10, true);
    map_sub_ = nh.subscribe("map", 1, &LocalizerNode::onMap, this);
    odom_sub_ = nh.subscribe("odom", 20, &LocalizerNode::onOdom, this, ros::TransportHints().tcpNoDelay());
    initial_pose_sub_ = nh.subscribe("initialpose", 2, &LocalizerNode::onInitialPose, this);
    // A scan waits until odometry reaches its stamp.
    scan_filter_.setTargetFrame(odom_frame_);
    scan_filter_.registerCallback(&LocalizerNode::onScan, this);
    if (initial_pose_)
      ROS_INFO_NAMED(kLog, "initial pose (%.3f, %.3f, %.1f deg) in %s", initial_pose_->x, initial_pose_->y,
                     initial_pose_->theta * 180.0 / M_PI, map_frame_.c_str());
    else
      ROS_INFO_NAMED(kLog, "no ~initial_pose: waiting for /initialpose");
  }

 private:
  void onMap(const nav_msgs::OccupancyGrid& msg) {
    if (!msg.header.frame_id.empty() && msg.header.frame_id != map_frame_) {
      ROS_ERROR_NAMED(kLog, "/map in frame '%s', expected '%s': ignored", msg.header.frame_id.c_str(),
                      map_frame_.c_str());
      return;
    }
    OccupancyGrid grid;
    std::string why = gridFromMsg(msg, max_map_cells_, grid);
    if (why.empty()) {
      try {
        localizer_.setMap(grid);
      } catch (const std::invalid_argument& e) {  // a rotated origin
        why = e.what();
      }
    }
    if (!why.empty()) {
      ROS_ERROR_NAMED(kLog, "/map rejected (%s); %s", why.c_str(),
                      localizer_.hasMap() ? "keeping the previous map" : "no map to localize in");
      return;
    }
    ROS_INFO_NAMED(kLog, "map %ux%u at %.3f m, %d surface cells", msg.info.width, msg.info.height,
                   msg.info.resolution, localizer_.field().surfaceCells());
  }

  // base_footprint in odom at `stamp`, or nothing.
  std::optional<Pose2D> odomAt(const ros::Time& stamp) {
    try {
      return toPose2D(tf_buffer_.lookupTransform(odom_frame_, base_frame_, stamp).transform);
    } catch (const tf2::TransformException& e) {
      ROS_WARN_THROTTLE_NAMED(5.0, kLog, "no %s -> %s at %.3f: %s", odom_frame_.c_str(), base_frame_.c_str(),
                              stamp.toSec(), e.what());
      return std::nullopt;
    }
  }

  void onInitialPose(const geometry_msgs::PoseWithCovarianceStamped& msg) {
    if (!msg.header.frame_id.empty() && msg.header.frame_id != map_frame_) {
      ROS_ERROR_NAMED(kLog, "/initialpose in frame '%s', expected '%s': ignored", msg.header.frame_id.c_str(),
                      map_frame_.c_str());
      return;
    }
    Pose2D pose;
    if (const std::string why = poseFromMsg(msg.pose.pose, pose); !why.empty()) {
      ROS_ERROR_NAMED(kLog, "/initialpose ignored: %s", why.c_str());
      return;
    }
    if (localizer_.hasMap() && !localizer_.field().contains(pose.x, pose.y)) {
      ROS_ERROR_NAMED(kLog, "/initialpose (%.3f, %.3f) ignored: outside the map", pose.x, pose.y);
      return;
    }
    // Odometry where the estimate was given; the latest when that is not (yet or any more) in the buffer.
    std::optional<Pose2D> odom = odomAt(msg.header.stamp);
    if (!odom) odom = odomAt(ros::Time(0));
    if (!odom) {
      ROS_ERROR_NAMED(kLog, "/initialpose ignored: no odometry yet");
      return;
    }
    seeded_ = msg.header.stamp.isZero() ? ros::Time::now() : msg.header.stamp;
    localizer_.seed(pose, *odom, seeded_.toSec());
    ROS_INFO_NAMED(kLog, "reseeded at (%.3f, %.3f, %.1f deg) from /initialpose", pose.x, pose.y,
                   pose.theta * 180.0 / M_PI);
  }

  void onOdom(const nav_msgs::Odometry& msg) {
    last_odom_ = msg.header.stamp;
    if (localizer_.seeded() && localizer_.hasMap()) publishMapToOdom(msg.header.stamp);
  }

  void onScan(const sensor_msgs::LaserScan::ConstPtr& msg) {
    const double cpu_start = threadCpuMs();
    const ros::Time stamp = msg->header.stamp;
    const std::optional<Pose2D> odom = odomAt(stamp);
    if (!odom) return;
    Pose2D mount;
    try {
      mount = toPose2D(tf_buffer_.lookupTransform(base_frame_, msg->header.frame_id, stamp).transform);
    } catch (const tf2::TransformException& e) {
      ROS_WARN_THROTTLE_NAMED(5.0, kLog, "no %s -> %s: %s", base_frame_.c_str(), msg->header.frame_id.c_str(),
                              e.what());
      return;
    }
    if (!localizer_.seeded() && initial_pose_) {
      seeded_ = stamp;
      localizer_.seed(*initial_pose_, *odom, stamp.toSec());
    }

    RangeScan scan;
    scan.angle_min = msg->angle_min;
    scan.angle_increment = msg->angle_increment;
    scan.range_min = msg->range_min;
    scan.range_max = msg->range_max;
    scan.ranges = msg->ranges;
    LocalizerUpdate u;
    try {
      u = localizer_.update(stamp.toSec(), *odom, scanPoints(scan, mount, max_beams_).points);
    } catch (const std::invalid_argument& e) {
      ROS_ERROR_THROTTLE_NAMED(5.0, kLog, "scan ignored: %s", e.what());
      return;
    }
    if (localizer_.seeded() && localizer_.hasMap()) {
      publishEstimate(stamp);
      if (last_odom_.isZero() || stamp - last_odom_ > ros::Duration(1.0)) publishMapToOdom(stamp);
    }
    publishStatus(stamp, u, threadCpuMs() - cpu_start);
  }

  void publishMapToOdom(const ros::Time& stamp) {
    const ros::Time post_dated = stamp + transform_tolerance_;
    // tf takes one transform per stamp, in order; a clock that went back a second or more started again.
    if (post_dated <= last_sent_ && last_sent_ - post_dated < ros::Duration(1.0)) return;
    last_sent_ = post_dated;
    geometry_msgs::TransformStamped t;
    t.header.stamp = post_dated;
    t.header.frame_id = map_frame_;
    t.child_frame_id = odom_frame_;
    const Pose2D map_odom = localizer_.mapToOdom();
    t.transform.translation.x = map_odom.x;
    t.transform.translation.y = map_odom.y;
    t.transform.rotation = quaternionFromYaw(map_odom.theta);
    tf_broadcaster_.sendTransform(t);
  }

  void publishEstimate(const ros::Time& stamp) {
    geometry_msgs::PoseWithCovarianceStamped pose;
    pose.header.stamp = stamp;
    pose.header.frame_id = map_frame_;
    pose.pose.pose = toPoseMsg(localizer_.pose());
    // (x, y, theta) into the 6x6 row-major (x, y, z, roll, pitch, yaw) covariance.
    const int index[3] = {0, 1, 5};
    const Eigen::Matrix3d& c = localizer_.covariance();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) pose.pose.covariance[6 * index[i] + index[j]] = c(i, j);
    pose_pub_.publish(pose);
  }

  void publishStatus(const ros::Time& stamp, const LocalizerUpdate& u, double cpu_ms) {
    LocalizationStatus s;
    s.header.stamp = stamp;
    s.header.frame_id = map_frame_;
    s.state = static_cast<uint8_t>(u.state);
    s.match_quality = static_cast<float>(u.quality);
    s.returns = static_cast<uint32_t>(u.returns);
    s.constraint = static_cast<float>(u.constraint);
    s.time_since_match = static_cast<float>(u.time_since_match);
    s.seeded = seeded_;
    s.searched = u.searched;
    s.cpu_ms = static_cast<float>(cpu_ms);
    s.message = u.message;
    if (u.state != last_state_)
      ROS_INFO_NAMED(kLog, "%s: %s", toString(u.state), u.message.c_str());
    last_state_ = u.state;
    status_pub_.publish(s);
  }

  Localizer localizer_;
  std::string map_frame_, odom_frame_, base_frame_;
  ros::Duration transform_tolerance_;
  int max_beams_ = 360;
  std::size_t max_map_cells_ = caps::kMaxMapCells;
  std::optional<Pose2D> initial_pose_;
  ros::Time seeded_;
  ros::Time last_odom_, last_sent_;  // stamps of the latest /odom and of the latest map -> odom sent
  std::optional<LocalizationState> last_state_;

  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  tf2_ros::TransformBroadcaster tf_broadcaster_;
  message_filters::Subscriber<sensor_msgs::LaserScan> scan_sub_;
  tf2_ros::MessageFilter<sensor_msgs::LaserScan> scan_filter_;
  ros::Subscriber map_sub_, odom_sub_, initial_pose_sub_;
  ros::Publisher pose_pub_, status_pub_;
};

}  // namespace tb3_fsr

int main(int argc, char** argv) {
  ros::init(argc, argv, "localizer");
  ros::NodeHandle nh, pnh("~");
  ros::Time::waitForValid();
  try {
    tb3_fsr::LocalizerNode node(nh, pnh);
    ros::spin();
  } catch (const tb3_fsr::ParamError& e) {
    ROS_FATAL_NAMED(tb3_fsr::kLog, "invalid parameter: %s", e.what());
    return 1;
  }
  return 0;
}

#include "sim2d_ros.h"

#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/callback_queue.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/Bool.h>
#include <std_msgs/Float32.h>
#include <visualization_msgs/Marker.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <thread>

#include "sim2d_markers.h"
#include "sim2d_params.h"
#include "tb3_fsr/Contact.h"
#include "tb3_fsr/common/caps.h"
#include "tb3_fsr/ros/conversions.h"
#include "tb3_fsr/ros/params.h"
#include "tb3_sim2d/primitive_world.h"
#include "tb3_sim2d/world_file.h"

namespace tb3_sim2d {

namespace {

constexpr char kLog[] = "sim2d";

using tb3_fsr::finiteParam;
using tb3_fsr::stringParam;

geometry_msgs::TransformStamped transform(const ros::Time& stamp, const std::string& parent, const std::string& child,
                                          const tb3_fsr::Pose2D& p, double z = 0.0) {
  geometry_msgs::TransformStamped t;
  t.header.stamp = stamp;
  t.header.frame_id = parent;
  t.child_frame_id = child;
  t.transform.translation.x = p.x;
  t.transform.translation.y = p.y;
  t.transform.translation.z = z;
  t.transform.rotation = tb3_fsr::quaternionFromYaw(p.theta);
  return t;
}

}  // namespace

Sim2dNode::Sim2dNode(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
  const std::string world_path = stringParam(pnh, "world", "");
  if (world_path.empty())
    throw tb3_fsr::ParamError("parameter " + pnh.resolveName("world") +
                              " (a world YAML or a map_server YAML) is required");
  const WorldFile world =
      loadWorld(world_path, static_cast<std::size_t>(tb3_fsr::positiveIntParam(
                                pnh, "max_map_cells", static_cast<int>(tb3_fsr::caps::kMaxMapCells))));

  // The start pose: parameters override the world's hint; without either, the origin.
  tb3_fsr::Pose2D start = world.start.value_or(tb3_fsr::Pose2D{});
  start.x = finiteParam(pnh, "start_x", start.x);
  start.y = finiteParam(pnh, "start_y", start.y);
  start.theta = finiteParam(pnh, "start_yaw", start.theta);

  const SimulatorConfig config = loadSimulatorConfig(pnh);
  sim_ = std::make_unique<Simulator>(world.world, config, start, world.movers);
  shapes_ = world.shapes;

  frames_.map = stringParam(pnh, "map_frame", frames_.map);
  frames_.odom = stringParam(pnh, "odom_frame", frames_.odom);
  frames_.base = stringParam(pnh, "base_frame", frames_.base);
  frames_.base_link = stringParam(pnh, "base_link_frame", frames_.base_link);
  frames_.laser = stringParam(pnh, "laser_frame", frames_.laser);
  base_link_height_ = finiteParam(pnh, "base_link_height", base_link_height_);
  laser_height_ = finiteParam(pnh, "laser/z", laser_height_);
  publish_map_odom_ = tb3_fsr::boolParam(pnh, "publish_map_odom", true);
  const double marker_rate = tb3_fsr::positiveParam(pnh, "marker_rate", 10.0);
  steps_per_marker_ = std::max<uint64_t>(1, static_cast<uint64_t>(std::llround(1.0 / (marker_rate * config.step))));

  publish_clock_ = tb3_fsr::boolParam(nh, "/use_sim_time", false);
  double factor = tb3_fsr::nonNegativeParam(pnh, "real_time_factor", 1.0);
  if (!publish_clock_ && factor != 1.0) {
    ROS_WARN_NAMED(kLog, "real_time_factor %.3g needs use_sim_time; running in wall-clock time (factor 1)", factor);
    factor = 1.0;
  }
  real_time_factor_ = factor;
  time_offset_ = publish_clock_ ? ros::Time(0) : ros::Time(ros::WallTime::now().toSec());
  std::vector<std::string> lockstep_nodes = tb3_fsr::stringListParam(pnh, "lockstep_nodes");
  if (!lockstep_nodes.empty() && !publish_clock_) {
    ROS_WARN_NAMED(kLog, "~lockstep_nodes needs use_sim_time: running without lockstep");
  } else if (!lockstep_nodes.empty()) {
    for (std::string& n : lockstep_nodes) n = ros::names::resolve(n);
    lockstep_ = std::make_unique<LockstepBarrier>(lockstep_nodes);
    lockstep_timeout_ = tb3_fsr::positiveParam(pnh, "lockstep_timeout", lockstep_timeout_);
    lockstep_sub_ = nh.subscribe("sim/lockstep_ack", 100, &Sim2dNode::onLockstepAnswer, this,
                                 ros::TransportHints().tcpNoDelay());
  }

  // Queues hold a burst of catch-up steps (see StepPacer), and the seconds a recorder stalls in lockstep (tens
  // of steps per wall millisecond), without dropping messages.
  constexpr uint32_t kQueue = 10000;
  odom_pub_ = nh.advertise<nav_msgs::Odometry>("odom", kQueue);
  truth_pub_ = nh.advertise<nav_msgs::Odometry>("base_pose_ground_truth", kQueue);
  scan_pub_ = nh.advertise<sensor_msgs::LaserScan>("scan", 100);
  collision_pub_ = nh.advertise<std_msgs::Bool>("collision", kQueue);
  marker_pub_ = nh.advertise<visualization_msgs::Marker>("sim/footprint", 2);
  if (publish_clock_) clock_pub_ = nh.advertise<rosgraph_msgs::Clock>("/clock", 100);
  cmd_sub_ = nh.subscribe("cmd_vel", 10, &Sim2dNode::onCommand, this, ros::TransportHints().tcpNoDelay());
  // A localizer takes /initialpose as an estimate of the pose: then it must not move the robot.
  if (tb3_fsr::boolParam(pnh, "teleport_on_initialpose", true))
    initial_pose_sub_ = nh.subscribe("initialpose", 2, &Sim2dNode::onInitialPose, this);
  else
    ROS_INFO_NAMED(kLog, "teleport_on_initialpose is false: /initialpose does not move the robot");
  reset_srv_ = nh.advertiseService("sim/reset", &Sim2dNode::onReset, this);

  world_pub_ = nh.advertise<visualization_msgs::MarkerArray>("sim/world", 1, true);
  contact_pub_ = nh.advertise<tb3_fsr::Contact>("sim/contact", 10, true);
  clearance_pub_ = nh.advertise<std_msgs::Float32>("sim/clearance", 10);
  if (!sim_->movers().empty()) movers_pub_ = nh.advertise<visualization_msgs::MarkerArray>("sim/movers", 2);

  publishStatic();
  publishWorld();
  publishContact();
  ROS_INFO_NAMED(kLog, "world '%s' (%s, %zu movers) from %s, start (%.3f, %.3f, %.3f), step %.3f s, %s time, "
                 "real-time factor %.3g%s", world.name.c_str(),
                 world.bitmap ? (world.shapes ? "bitmap and shapes" : "bitmap") : "shapes", world.movers.size(),
                 world_path.c_str(), start.x, start.y, start.theta, config.step,
                 publish_clock_ ? "simulated" : "wall-clock", factor,
                 lockstep_ ? " (lockstep)" : factor == 0.0 ? " (as fast as possible)" : "");
  if (lockstep_) {
    std::string names;
    for (const std::string& n : lockstep_->nodes()) names += " " + n;
    ROS_INFO_NAMED(kLog, "lockstep: every step waits up to %.3f s of wall time for an answer from%s",
                   lockstep_timeout_, names.c_str());
  }
}

ros::Time Sim2dNode::stamp() const { return time_offset_ + ros::Duration(sim_->time()); }

void Sim2dNode::onCommand(const ros::MessageEvent<const geometry_msgs::Twist>& event) {
  const geometry_msgs::Twist& msg = *event.getConstMessage();
  if (lockstep_) lockstep_->onCommand(event.getPublisherName());
  switch (sim_->setCommand({msg.linear.x, msg.angular.z})) {
    case CommandStatus::kRejected:
      ROS_WARN_THROTTLE_NAMED(1.0, kLog, "non-finite cmd_vel (v %f, omega %f) rejected: robot stopped",
                              msg.linear.x, msg.angular.z);
      break;
    case CommandStatus::kLimited:
      ROS_DEBUG_THROTTLE_NAMED(1.0, kLog, "cmd_vel (v %f, omega %f) scaled back to the Burger's limits",
                               msg.linear.x, msg.angular.z);
      break;
    case CommandStatus::kAccepted:
      break;
  }
}

void Sim2dNode::onLockstepAnswer(const ros::MessageEvent<const std_msgs::Header>& event) {
  const std_msgs::Header& h = *event.getConstMessage();
  lockstep_->onAnswer(event.getPublisherName(), static_cast<int64_t>(h.stamp.toNSec()),
                      h.frame_id == "cmd_vel" ? h.seq : 0);
}

void Sim2dNode::waitForLockstep() {
  const int64_t step = static_cast<int64_t>(stamp().toNSec());
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(lockstep_timeout_);
  while (ros::ok() && !lockstep_->complete(step)) {
    const ros::WallDuration left = deadline - ros::WallTime::now();
    if (left <= ros::WallDuration(0)) {
      std::string names;
      for (const std::string& n : lockstep_->missing(step)) names += " " + n;
      ROS_WARN_THROTTLE_NAMED(1.0, kLog, "lockstep: no answer to step %.2f s within %.3f s of wall time from%s: "
                              "stepping on", sim_->time(), lockstep_timeout_, names.c_str());
      lockstep_->forgetLostCommands();
      return;
    }
    // Commands, teleports and resets that arrive meanwhile apply before the next step, as in spinOnce.
    ros::getGlobalCallbackQueue()->callAvailable(left);
  }
}

void Sim2dNode::onInitialPose(const geometry_msgs::PoseWithCovarianceStamped& msg) {
  if (!msg.header.frame_id.empty() && msg.header.frame_id != frames_.map) {
    ROS_WARN_NAMED(kLog, "initialpose in frame '%s' ignored: expected '%s'", msg.header.frame_id.c_str(),
                   frames_.map.c_str());
    return;
  }
  tb3_fsr::Pose2D pose;
  if (const std::string why = tb3_fsr::poseFromMsg(msg.pose.pose, pose); !why.empty()) {
    ROS_WARN_NAMED(kLog, "initialpose ignored: %s", why.c_str());
    return;
  }
  if (const TeleportStatus status = sim_->teleport(pose); status != TeleportStatus::kDone) {
    const Bounds b = sim_->world().bounds();
    ROS_WARN_NAMED(kLog, "initialpose (%.3f, %.3f, %.3f) ignored: %s (the world spans [%.2f, %.2f] x [%.2f, %.2f])",
                   pose.x, pose.y, pose.theta, toString(status), b.min.x, b.max.x, b.min.y, b.max.y);
    return;
  }
  ROS_INFO_NAMED(kLog, "teleported to (%.3f, %.3f, %.3f)", pose.x, pose.y, pose.theta);
}

bool Sim2dNode::onReset(std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
  sim_->reset();
  ROS_INFO_NAMED(kLog, "reset to the start pose");
  return true;
}

void Sim2dNode::publishStatic() {
  const ros::Time t = stamp();
  static_tf_.sendTransform(
      {transform(t, frames_.base, frames_.base_link, {}, base_link_height_),
       transform(t, frames_.base_link, frames_.laser, sim_->config().laser.mount, laser_height_)});
}

void Sim2dNode::publishWorld() {
  // The shapes of the world for RViz (a bitmap is its own picture: serve it as a map).
  if (!shapes_) return;
  visualization_msgs::MarkerArray array;
  array.markers.push_back(worldMarker(frames_.map, *shapes_));
  array.markers.back().header.stamp = stamp();
  world_pub_.publish(array);
}

void Sim2dNode::publishStep(bool scan_due) {
  const ros::Time t = stamp();
  if (publish_clock_) {
    rosgraph_msgs::Clock clock;
    clock.clock = t;
    clock_pub_.publish(clock);
  }
  const Twist2D& twist = sim_->twist();

  std::vector<geometry_msgs::TransformStamped> tfs{transform(t, frames_.odom, frames_.base, sim_->odomPose())};
  if (publish_map_odom_) tfs.push_back(transform(t, frames_.map, frames_.odom, sim_->mapToOdom()));
  tf_.sendTransform(tfs);

  nav_msgs::Odometry odom;
  odom.header.stamp = t;
  odom.header.frame_id = frames_.odom;
  odom.child_frame_id = frames_.base;
  odom.pose.pose = tb3_fsr::toPoseMsg(sim_->odomPose());
  odom.twist.twist.linear.x = twist.v;
  odom.twist.twist.angular.z = twist.omega;
  odom_pub_.publish(odom);

  nav_msgs::Odometry truth = odom;
  truth.header.frame_id = frames_.map;
  truth.pose.pose = tb3_fsr::toPoseMsg(sim_->pose());
  truth_pub_.publish(truth);

  std_msgs::Bool collision;
  collision.data = sim_->inCollision();
  collision_pub_.publish(collision);
  publishContact();
  if (movers_pub_ && sim_->steps() % steps_per_marker_ == 0) publishMovers();
  // The least clearance since the last message: the metrics' min_clearance_m misses no step.
  least_clearance_ = std::min(least_clearance_, sim_->clearance());
  if (sim_->steps() % steps_per_marker_ == 0) {
    std_msgs::Float32 c;
    c.data = static_cast<float>(least_clearance_);
    clearance_pub_.publish(c);
    least_clearance_ = std::numeric_limits<double>::infinity();
  }

  if (scan_due) {
    const LaserConfig& lc = sim_->config().laser;
    sensor_msgs::LaserScan scan;
    scan.header.stamp = t;
    scan.header.frame_id = frames_.laser;
    scan.angle_min = lc.angle_min;
    scan.angle_increment = lc.angleIncrement();
    scan.angle_max = lc.angle_min + (lc.beams - 1) * lc.angleIncrement();
    scan.time_increment = 0.0;  // the whole scan is taken at one instant
    scan.scan_time = 1.0 / lc.rate;
    scan.range_min = lc.range_min;
    scan.range_max = lc.range_max;
    scan.ranges = sim_->scan();
    scan_pub_.publish(scan);
  }

  if (sim_->steps() % steps_per_marker_ == 0 && marker_pub_.getNumSubscribers() > 0) {
    visualization_msgs::Marker m = footprintMarker(frames_.base, sim_->config().robot.radius, sim_->inCollision());
    m.header.stamp = t;
    marker_pub_.publish(m);
  }
}

void Sim2dNode::publishContact() {
  const Contact& c = sim_->contact();
  if (contact_published_ && c.static_world == last_contact_.static_world && c.movers == last_contact_.movers &&
      c.robot_at_rest == last_contact_.robot_at_rest)
    return;
  tb3_fsr::Contact msg;
  msg.header.stamp = stamp();
  msg.header.frame_id = frames_.map;
  msg.static_world = c.static_world;
  msg.movers.assign(c.movers.begin(), c.movers.end());
  msg.kind = (c.static_world ? tb3_fsr::Contact::STATIC : 0) | (c.movers.empty() ? 0 : tb3_fsr::Contact::MOVER);
  msg.robot_at_rest = c.robot_at_rest;
  contact_pub_.publish(msg);
  if (c.any() && !last_contact_.any())
    ROS_WARN_NAMED(kLog, "contact with %s at (%.3f, %.3f)%s",
                   c.static_world ? (c.movers.empty() ? "the world" : "the world and a mover") : "a mover",
                   sim_->pose().x, sim_->pose().y, c.robot_at_rest ? " (the robot stood still)" : "");
  last_contact_ = c;
  contact_published_ = true;
}

void Sim2dNode::publishMovers() {
  // One cylinder per mover, as tall as a person's legs, and the id to tell them apart.
  visualization_msgs::MarkerArray array;
  const std::vector<Mover>& movers = sim_->movers();
  for (std::size_t i = 0; i < movers.size(); ++i) {
    visualization_msgs::Marker m;
    m.header.stamp = stamp();
    m.header.frame_id = frames_.map;
    m.ns = "movers";
    m.id = static_cast<int>(i);
    m.type = visualization_msgs::Marker::CYLINDER;
    m.action = visualization_msgs::Marker::ADD;
    m.pose.position.x = movers[i].position().x;
    m.pose.position.y = movers[i].position().y;
    m.pose.position.z = 0.25;
    m.pose.orientation.w = 1.0;
    m.scale.x = m.scale.y = 2.0 * movers[i].config().radius;
    m.scale.z = 0.5;
    m.color.r = 1.0;
    m.color.g = 0.5;
    m.color.b = 0.0;
    m.color.a = 0.8;
    m.lifetime = ros::Duration(1.0);
    array.markers.push_back(m);
  }
  movers_pub_.publish(array);
}

void Sim2dNode::run(uint64_t max_steps) {
  // On the wall clock the stamps must keep up with everyone's clock: catch up on lags of up to a second.
  StepPacer pacer(sim_->config().step, real_time_factor_, StepPacer::Clock::now(),
                  publish_clock_ ? std::chrono::milliseconds(10) : std::chrono::milliseconds(1000));
  if (!publish_clock_) time_offset_ = ros::Time(ros::WallTime::now().toSec()) - ros::Duration(sim_->time());
  while (ros::ok() && (max_steps == 0 || sim_->steps() < max_steps)) {
    std::this_thread::sleep_until(pacer.nextDeadline());
    ros::spinOnce();  // commands, teleports and resets apply before the step
    const bool scan_due = sim_->step();
    publishStep(scan_due);
    if (lockstep_) waitForLockstep();
    pacer.advance();
  }
}

}  // namespace tb3_sim2d

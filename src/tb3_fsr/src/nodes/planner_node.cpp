// planner: plans on the latched /map and the obstacle layer's marks from /scan (the combined costmap) with the
// planning core; the navigator asks it for each goal's route.
//   in:  /map (latched), /scan, tf (map -> the laser and the robot at each scan; request poses in other frames)
//   out: /costmap (the current one to each new subscriber, and on every map), /costmap_updates (map_msgs/OccupancyGridUpdate: the
//        window an update changed), /costmap/moving (nav_msgs/GridCells: marks of moving obstacles),
//        /planner/markers, /planner/status (latched, with the request's goal_id)
//   service /planner/make_plan (tb3_fsr/MakePlan): the sparse route between two poses and its status (served on
//     its own thread, so that a request does not wait behind the queued scans)
//   service /planner/clear_obstacles (tb3_fsr/ClearObstacles): forget the marks around a point (recovery)
// Parameters: config/planner.yaml, config/caps.yaml (max_map_cells). Bad requests never stop the node:
// ROS_ERROR, status, no path. A map it cannot use is INVALID_MAP, and planning goes on with the last good one.
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>

#include <geometry_msgs/PoseStamped.h>
#include <map_msgs/OccupancyGridUpdate.h>
#include <nav_msgs/GridCells.h>
#include <nav_msgs/OccupancyGrid.h>
#include <sensor_msgs/LaserScan.h>
#include <nav_msgs/Path.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include "tb3_fsr/ClearObstacles.h"
#include "tb3_fsr/MakePlan.h"
#include "tb3_fsr/PlannerStatus.h"
#include "tb3_fsr/common/caps.h"
#include "tb3_fsr/common/path.h"
#include "tb3_fsr/obstacles/obstacle_layer.h"
#include "tb3_fsr/planning/costmap.h"
#include "tb3_fsr/planning/planner_factory.h"
#include "tb3_fsr/planning/planner_params.h"
#include "tb3_fsr/ros/conversions.h"
#include "tb3_fsr/ros/params.h"

namespace tb3_fsr {

namespace {

constexpr char kLog[] = "planner";

// Under obstacles/ (obstacle_range, raytrace_range, persistence, ...).
ObstacleLayerParams loadObstacleLayerParams(const ros::NodeHandle& pnh) {
  ObstacleLayerParams p;
  p.obstacle_range = positiveParam(pnh, "obstacles/obstacle_range", p.obstacle_range);
  p.raytrace_range = positiveParam(pnh, "obstacles/raytrace_range", p.raytrace_range);
  p.persistence = positiveParam(pnh, "obstacles/persistence", p.persistence);
  p.moving_persistence = positiveParam(pnh, "obstacles/moving_persistence", p.moving_persistence);
  p.moving_window = nonNegativeParam(pnh, "obstacles/moving_window", p.moving_window);
  p.moving_clearance = nonNegativeParam(pnh, "obstacles/moving_clearance", p.moving_clearance);
  p.moving_evidence = positiveIntParam(pnh, "obstacles/moving_evidence", p.moving_evidence);
  p.static_margin = nonNegativeParam(pnh, "obstacles/static_margin", p.static_margin);
  p.footprint_clearing = nonNegativeParam(pnh, "obstacles/footprint_clearing", p.footprint_clearing);
  requireValid(pnh, validate(p));
  return p;
}

visualization_msgs::Marker lineMarker(const std::string& ns, int type, double width, float r, float g, float b) {
  visualization_msgs::Marker m;
  m.ns = ns;
  m.id = 0;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.scale.x = width;
  m.color.r = r, m.color.g = g, m.color.b = b, m.color.a = 1.0f;
  return m;
}

}  // namespace

class PlannerNode {
 public:
  PlannerNode(ros::NodeHandle& nh, ros::NodeHandle& pnh) : nh_(nh), tf_listener_(tf_buffer_) {
    planner_name_ = stringParam(pnh, "planner", "birrt");
    global_frame_ = stringParam(pnh, "global_frame", "map");
    robot_frame_ = stringParam(pnh, "robot_frame", "base_footprint");
    tf_timeout_ = nonNegativeParam(pnh, "tf_timeout", 0.5);
    costmap_params_ = loadCostmapParams(RosParams(pnh));
    const PlannerConfig config = loadPlannerConfig(RosParams(pnh));
    max_map_cells_ =
        static_cast<std::size_t>(positiveIntParam(pnh, "max_map_cells", static_cast<int>(caps::kMaxMapCells)));
    try {
      planner_ = makePlanner(planner_name_, config);
    } catch (const std::invalid_argument& e) {
      throw ParamError(pnh.resolveName("planner") + ": " + e.what());
    }

    obstacles_ = boolParam(pnh, "obstacles/enabled", true);
    layer_params_ = loadObstacleLayerParams(pnh);
    scan_wait_ = nonNegativeParam(pnh, "obstacles/tf_wait", 0.5);

    // Latched in effect: each subscriber gets the current costmap (marks included) when it connects, as
    // costmap_2d does (a latched message would be the first costmap), then the updates.
    costmap_pub_ = nh.advertise<nav_msgs::OccupancyGrid>("costmap", 1, [this](const ros::SingleSubscriberPublisher& s) {
      const std::lock_guard<std::mutex> lock(costmap_mutex_);
      if (costmap_) s.publish(costmapMsg());
    });
    update_pub_ = nh.advertise<map_msgs::OccupancyGridUpdate>("costmap_updates", 10);
    moving_pub_ = nh.advertise<nav_msgs::GridCells>("costmap/moving", 2, true);
    markers_pub_ = nh.advertise<visualization_msgs::MarkerArray>("planner/markers", 1, true);
    status_pub_ = nh.advertise<tb3_fsr::PlannerStatus>("planner/status", 10, true);
    map_sub_ = nh.subscribe("map", 1, &PlannerNode::onMap, this);
    // make_plan has its own thread: a request waits for at most one costmap update, not for the scans queued
    // before it.
    ros::NodeHandle plan_nh(nh);
    plan_nh.setCallbackQueue(&plan_queue_);
    service_ = plan_nh.advertiseService("planner/make_plan", &PlannerNode::onMakePlan, this);
    clear_service_ = nh.advertiseService("planner/clear_obstacles", &PlannerNode::onClearObstacles, this);
    if (obstacles_) {
      scan_sub_ = nh.subscribe("scan", 5, &PlannerNode::onScan, this);
      scan_timer_ = nh.createTimer(ros::Duration(0.05), [this](const ros::TimerEvent&) { placePendingScan(); });
    }
    ROS_INFO_NAMED(kLog, "%s, inflation %.3f m, K=%d connections, time budget %.2f s, seed %llu",
                   planner_name_.c_str(), costmap_params_.inflation_radius, config.birrt.trees.connections,
                   config.common.time_budget, static_cast<unsigned long long>(config.common.seed));
    plan_spinner_.start();
  }

 private:
  void onMap(const nav_msgs::OccupancyGrid& msg) {
    OccupancyGrid grid;
    if (const std::string why = gridFromMsg(msg, max_map_cells_, grid); !why.empty()) {
      // No goal of the navigator's is concerned: an empty goal_id.
      reject("", PlanStatus::kInvalidMap, "map on " + map_sub_.getTopic() + " rejected: " + why +
                                              (costmap_ ? "; planning on the last good map" : "; no map yet"));
      return;
    }
    const std::lock_guard<std::mutex> lock(costmap_mutex_);
    costmap_.emplace(grid, costmap_params_);  // cannot throw: grid and parameters are checked
    static_costmap_ = costmap_;
    layer_.emplace(*costmap_, layer_params_);  // marks of an older map do not carry over
    map_load_time_ = msg.info.map_load_time;
    costmap_pub_.publish(costmapMsg());
    const std::string layer = obstacles_ ? ", obstacle layer from " + scan_sub_.getTopic() : "";
    ROS_INFO_NAMED(kLog, "costmap %ux%u, %zu free cells%s", msg.info.width, msg.info.height, costmap_->freeCellCount(),
                   layer.c_str());
  }

  nav_msgs::OccupancyGrid costmapMsg() const {
    nav_msgs::OccupancyGrid out = toMsg(costmap_->toOccupancyGrid());
    out.header.frame_id = global_frame_;
    out.header.stamp = ros::Time::now();
    out.info.map_load_time = map_load_time_;
    return out;
  }

  // A scan waits (at most obstacles/tf_wait) for the transform at its stamp: with a localizer, map -> odom
  // arrives a little after the scan.
  void onScan(const sensor_msgs::LaserScan::ConstPtr& scan) {
    pending_scan_ = scan;
    placePendingScan();
  }

  void placePendingScan() {
    if (!pending_scan_ || !layer_) return;
    const sensor_msgs::LaserScan::ConstPtr held = pending_scan_;  // the message outlives pending_scan_.reset()
    const sensor_msgs::LaserScan& scan = *held;
    geometry_msgs::TransformStamped tf, robot;
    try {
      tf = tf_buffer_.lookupTransform(global_frame_, scan.header.frame_id, scan.header.stamp);
      robot = tf_buffer_.lookupTransform(global_frame_, robot_frame_, scan.header.stamp);
    } catch (const tf2::TransformException& e) {
      ROS_DEBUG_NAMED(kLog, "scan stamped %.3f waits: %s", scan.header.stamp.toSec(), e.what());
      if ((ros::Time::now() - scan.header.stamp).toSec() > scan_wait_) {
        ROS_WARN_THROTTLE_NAMED(5.0, kLog, "scan stamped %.3f dropped: %s", scan.header.stamp.toSec(), e.what());
        pending_scan_.reset();
      }
      return;
    }
    pending_scan_.reset();
    PlacedScan placed;
    placed.time = scan.header.stamp.toSec();
    placed.sensor = toPose2D(tf.transform);
    placed.angle_min = scan.angle_min;
    placed.angle_increment = scan.angle_increment;
    placed.range_min = scan.range_min;
    placed.range_max = scan.range_max;
    placed.ranges = scan.ranges;
    placed.robot = position(toPose2D(robot.transform));
    applyLayerChange(layer_->addScan(placed), scan.header.stamp);
  }

  // Re-inflates the combined costmap where the marks changed and publishes that window.
  void applyLayerChange(const GridWindow& changed, const ros::Time& stamp) {
    const std::lock_guard<std::mutex> lock(costmap_mutex_);
    const bool moving_before = !moving_.cells.empty();
    if (!changed.empty()) {
      const GridWindow w = costmap_->update(layer_->combined(), changed);
      map_msgs::OccupancyGridUpdate u;
      u.header.frame_id = global_frame_;
      u.header.stamp = stamp;
      u.x = w.min_x;
      u.y = w.min_y;
      u.width = w.width();
      u.height = w.height();
      u.data.reserve(static_cast<std::size_t>(u.width) * u.height);
      for (int y = w.min_y; y <= w.max_y; ++y)
        for (int x = w.min_x; x <= w.max_x; ++x) u.data.push_back(costmap_->value({x, y}));
      update_pub_.publish(u);
    }
    moving_.header.frame_id = global_frame_;
    moving_.header.stamp = stamp;
    moving_.cell_width = moving_.cell_height = static_cast<float>(costmap_->resolution());
    moving_.cells.clear();
    for (const Cell& c : layer_->movingCells()) moving_.cells.push_back(toPointMsg(costmap_->grid().cellToWorld(c)));
    if (!moving_.cells.empty() || moving_before) moving_pub_.publish(moving_);
  }

  bool onClearObstacles(ClearObstacles::Request& req, ClearObstacles::Response& res) {
    if (!layer_) return true;
    const std::size_t before = layer_->markedCount();
    const double radius = req.radius > 0.0 && std::isfinite(req.radius) ? req.radius : std::numeric_limits<double>::infinity();
    applyLayerChange(layer_->clear({req.x, req.y}, radius), ros::Time::now());
    res.cleared = static_cast<uint32_t>(before - layer_->markedCount());
    ROS_INFO_NAMED(kLog, "obstacle layer: %u marks cleared within %.2f m of (%.2f, %.2f)", res.cleared, req.radius,
                   req.x, req.y);
    return true;
  }

  // A pose in the global frame, or an error message.
  std::optional<Pose2D> inGlobalFrame(const geometry_msgs::PoseStamped& pose, std::string* error) {
    Pose2D planar;
    if (*error = poseFromMsg(pose.pose, planar); !error->empty()) return std::nullopt;
    if (pose.header.frame_id.empty() || pose.header.frame_id == global_frame_) return planar;
    geometry_msgs::PoseStamped out;
    try {
      out = tf_buffer_.transform(pose, global_frame_, ros::Duration(tf_timeout_));
    } catch (const tf2::TransformException& e) {
      *error = "cannot transform the pose from '" + pose.header.frame_id + "' to '" + global_frame_ + "': " + e.what();
      return std::nullopt;
    }
    return toPose2D(out.pose);
  }

  bool onMakePlan(MakePlan::Request& req, MakePlan::Response& res) {
    std::string error;
    const std::optional<Pose2D> start = inGlobalFrame(req.start, &error);
    if (!start) {
      res.status = reject(req.goal_id, PlanStatus::kInvalidRequest, "start: " + error);
      return true;
    }
    const std::optional<Pose2D> goal = inGlobalFrame(req.goal, &error);
    if (!goal) {
      res.status = reject(req.goal_id, PlanStatus::kInvalidRequest, "goal: " + error);
      return true;
    }
    res.status = plan(req.goal_id, *start, *goal, &res.plan);  // the plan stays empty unless the status is OK
    return true;
  }

  // Plans, publishes status and markers, fills `path` on success.
  PlannerStatus plan(const std::string& goal_id, const Pose2D& start, const Pose2D& goal, nav_msgs::Path* path) {
    const std::lock_guard<std::mutex> lock(costmap_mutex_);
    if (!costmap_) return reject(goal_id, PlanStatus::kNoMap, "no map received on " + map_sub_.getTopic() + " yet");
    const PlanResult r = planner_->plan(*costmap_, position(start), position(goal));
    const ros::Time stamp = ros::Time::now();
    publishMarkers(r, stamp);
    if (!r.ok()) {
      // Is it the obstacle layer's doing? The request on the static map alone says.
      const bool blocking = r.status == PlanStatus::kStartOccupied || r.status == PlanStatus::kGoalOccupied ||
                            r.status == PlanStatus::kNoPath;
      if (blocking && static_costmap_ && checkRequest(*static_costmap_, position(start), position(goal)).ok())
        return reject(goal_id, r.status, r.message + " (free on the map: obstacles that are not on it block the way)",
                      &r, true);
      return reject(goal_id, r.status, r.message, &r);
    }
    path->header.frame_id = global_frame_;
    path->header.stamp = stamp;
    path->poses.clear();
    for (const Pose2D& p : planPoses(r.path, start.theta, goal.theta)) {
      geometry_msgs::PoseStamped pose;
      pose.header = path->header;
      pose.pose = toPoseMsg(p);
      path->poses.push_back(pose);
    }
    ROS_INFO_NAMED(kLog, "%zu vertices, %.2f m, %.2f ms, %zu nodes", r.path.size(), r.length, r.time_ms, r.nodes);
    return publishStatus(goal_id, r, "", stamp);
  }

  PlannerStatus reject(const std::string& goal_id, PlanStatus status, const std::string& message,
                       const PlanResult* r = nullptr, bool obstacles_block = false) {
    ROS_ERROR_NAMED(kLog, "%s: %s", statusName(status), message.c_str());
    PlanResult failed;
    if (r != nullptr) failed = *r;
    failed.status = status;
    return publishStatus(goal_id, failed, message, ros::Time::now(), obstacles_block);
  }

  PlannerStatus publishStatus(const std::string& goal_id, const PlanResult& r, const std::string& message,
                              const ros::Time& stamp, bool obstacles_block = false) {
    tb3_fsr::PlannerStatus s;
    s.header.stamp = stamp;
    s.header.frame_id = global_frame_;
    s.goal_id = goal_id;
    s.code = static_cast<uint8_t>(r.status);
    s.message = message.empty() ? (r.ok() ? "ok" : r.message) : message;
    s.planner = planner_name_;
    s.planning_time_ms = r.time_ms;
    s.length = r.ok() ? r.length : 0.0;
    s.node_count = static_cast<uint32_t>(r.nodes);
    s.obstacles_block = obstacles_block;
    status_pub_.publish(s);
    return s;
  }

  void publishMarkers(const PlanResult& r, const ros::Time& stamp) {
    visualization_msgs::MarkerArray array;
    visualization_msgs::Marker clear;
    clear.action = visualization_msgs::Marker::DELETEALL;
    array.markers.push_back(clear);
    auto segments = [&](const std::string& ns, const std::vector<Segment>& edges, float red, float green, float blue) {
      if (edges.empty()) return;
      visualization_msgs::Marker m = lineMarker(ns, visualization_msgs::Marker::LINE_LIST, 0.02, red, green, blue);
      for (const Segment& e : edges) m.points.push_back(toPointMsg(e.first)), m.points.push_back(toPointMsg(e.second));
      array.markers.push_back(m);
    };
    auto strip = [&](const std::string& ns, const std::vector<Point2D>& points, double width, float red, float green,
                     float blue) {
      if (points.size() < 2) return;
      visualization_msgs::Marker m = lineMarker(ns, visualization_msgs::Marker::LINE_STRIP, width, red, green, blue);
      for (const Point2D& p : points) m.points.push_back(toPointMsg(p));
      array.markers.push_back(m);
    };
    segments("start_tree", r.debug.start_tree, 0.1f, 0.7f, 0.1f);
    segments("goal_tree", r.debug.goal_tree, 0.1f, 0.3f, 0.9f);
    segments("connections", r.debug.connections, 1.0f, 0.8f, 0.0f);
    strip("astar_route", r.debug.route, 0.04, 1.0f, 0.4f, 0.0f);
    if (r.ok()) strip("path", r.path, 0.05, 0.9f, 0.0f, 0.9f);
    for (auto& m : array.markers) m.header.frame_id = global_frame_, m.header.stamp = stamp;
    markers_pub_.publish(array);
  }

  ros::NodeHandle nh_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  std::string planner_name_, global_frame_, robot_frame_;
  double tf_timeout_ = 0.5;
  CostmapParams costmap_params_;
  std::size_t max_map_cells_ = caps::kMaxMapCells;
  std::unique_ptr<Planner> planner_;
  std::optional<Costmap> costmap_;         // the static map with the obstacle layer's marks
  std::optional<Costmap> static_costmap_;  // the static map alone
  bool obstacles_ = true;
  ObstacleLayerParams layer_params_;
  std::optional<ObstacleLayer> layer_;
  double scan_wait_ = 0.5;
  sensor_msgs::LaserScan::ConstPtr pending_scan_;
  nav_msgs::GridCells moving_;
  ros::Time map_load_time_;
  ros::Publisher costmap_pub_, update_pub_, moving_pub_, markers_pub_, status_pub_;
  ros::Subscriber map_sub_, scan_sub_;
  ros::ServiceServer service_, clear_service_;
  ros::Timer scan_timer_;
  // The costmaps, the layer's grid they come from and the planner, shared by the scans' thread and make_plan's.
  std::mutex costmap_mutex_;
  ros::CallbackQueue plan_queue_;
  ros::AsyncSpinner plan_spinner_{1, &plan_queue_};  // last: stopped before the rest goes
};

}  // namespace tb3_fsr

int main(int argc, char** argv) {
  ros::init(argc, argv, "planner");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  // Under use_sim_time, stamps are zero until the first /clock: wait so that no plan carries stamp 0.
  ros::Time::waitForValid();
  try {
    tb3_fsr::PlannerNode node(nh, pnh);
    ros::spin();
  } catch (const tb3_fsr::ParamError& e) {
    ROS_FATAL_NAMED(tb3_fsr::kLog, "invalid parameter: %s", e.what());
    return 1;
  }
  return 0;
}

// planner: plans on the latched /map with the planning core and publishes the sparse route.
//   in:  /map (latched), /move_base_simple/goal, tf map -> base_footprint (the start)
//   out: /plan (latched nav_msgs/Path), /costmap (latched), /planner/markers, /planner/status
//   service ~make_plan (nav_msgs/GetPlan): plans between two given poses (returns the path, no /plan)
// Parameters: config/planner.yaml. Bad requests never stop the node: ROS_ERROR, status, no path.
#include <cmath>
#include <memory>
#include <optional>

#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/GetPlan.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include "planner_params.h"
#include "tb3_fsr/PlannerStatus.h"
#include "tb3_fsr/planning/costmap.h"
#include "tb3_fsr/planning/planner_factory.h"
#include "tb3_fsr/ros/conversions.h"
#include "tb3_fsr/ros/params.h"

namespace tb3_fsr {

namespace {

constexpr char kLog[] = "planner";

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
    costmap_params_ = loadCostmapParams(pnh);
    const PlannerParams p = loadPlannerParams(pnh);
    try {
      planner_ = makePlanner(planner_name_, p);
    } catch (const std::invalid_argument& e) {
      throw ParamError(pnh.resolveName("planner") + ": " + e.what());
    }

    plan_pub_ = nh.advertise<nav_msgs::Path>("plan", 1, true);
    costmap_pub_ = nh.advertise<nav_msgs::OccupancyGrid>("costmap", 1, true);
    markers_pub_ = nh.advertise<visualization_msgs::MarkerArray>("planner/markers", 1, true);
    status_pub_ = nh.advertise<tb3_fsr::PlannerStatus>("planner/status", 10);
    map_sub_ = nh.subscribe("map", 1, &PlannerNode::onMap, this);
    goal_sub_ = nh.subscribe("move_base_simple/goal", 10, &PlannerNode::onGoal, this);
    service_ = pnh.advertiseService("make_plan", &PlannerNode::onMakePlan, this);
    ROS_INFO_NAMED(kLog, "%s, inflation %.3f m, K=%d connections, time budget %.2f s, seed %llu",
                   planner_name_.c_str(), costmap_params_.inflation_radius, p.birrt.connections, p.time_budget,
                   static_cast<unsigned long long>(p.birrt.seed));
  }

 private:
  void onMap(const nav_msgs::OccupancyGrid& msg) {
    try {
      costmap_.emplace(fromMsg(msg), costmap_params_);
    } catch (const std::invalid_argument& e) {
      costmap_.reset();
      ROS_ERROR_NAMED(kLog, "map rejected: %s", e.what());
      return;
    }
    nav_msgs::OccupancyGrid out = toMsg(costmap_->toOccupancyGrid());
    out.header.frame_id = global_frame_;
    out.header.stamp = ros::Time::now();
    out.info.map_load_time = msg.info.map_load_time;
    costmap_pub_.publish(out);
    ROS_INFO_NAMED(kLog, "costmap %ux%u, %zu free cells", msg.info.width, msg.info.height, costmap_->freeCellCount());
  }

  // A pose in the global frame, or an error message.
  std::optional<Pose2D> inGlobalFrame(const geometry_msgs::PoseStamped& pose, std::string* error) {
    geometry_msgs::PoseStamped out = pose;
    if (!pose.header.frame_id.empty() && pose.header.frame_id != global_frame_) {
      try {
        out = tf_buffer_.transform(pose, global_frame_, ros::Duration(tf_timeout_));
      } catch (const tf2::TransformException& e) {
        *error = "cannot transform the pose from '" + pose.header.frame_id + "' to '" + global_frame_ + "': " + e.what();
        return std::nullopt;
      }
    }
    const auto& q = out.pose.orientation;
    if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z) || !std::isfinite(q.w)) {
      *error = "the orientation is not finite";
      return std::nullopt;
    }
    return toPose2D(out.pose);
  }

  void onGoal(const geometry_msgs::PoseStamped& goal_msg) {
    std::string error;
    const std::optional<Pose2D> goal = inGlobalFrame(goal_msg, &error);
    if (!goal) return reject(PlanStatus::kInvalidRequest, "goal: " + error);
    geometry_msgs::TransformStamped robot;
    try {
      robot = tf_buffer_.lookupTransform(global_frame_, robot_frame_, ros::Time(0), ros::Duration(tf_timeout_));
    } catch (const tf2::TransformException& e) {
      return reject(PlanStatus::kInvalidRequest,
                    "no start: no transform " + global_frame_ + " -> " + robot_frame_ + ": " + e.what());
    }
    nav_msgs::Path path;
    if (plan(toPose2D(robot.transform), *goal, &path)) plan_pub_.publish(path);
  }

  bool onMakePlan(nav_msgs::GetPlan::Request& req, nav_msgs::GetPlan::Response& res) {
    std::string error;
    const std::optional<Pose2D> start = inGlobalFrame(req.start, &error);
    if (!start) {
      reject(PlanStatus::kInvalidRequest, "start: " + error);
      return true;
    }
    const std::optional<Pose2D> goal = inGlobalFrame(req.goal, &error);
    if (!goal) {
      reject(PlanStatus::kInvalidRequest, "goal: " + error);
      return true;
    }
    plan(*start, *goal, &res.plan);  // an empty plan tells the caller it failed; the status says why
    return true;
  }

  // Plans, publishes status and markers, fills `path` on success.
  bool plan(const Pose2D& start, const Pose2D& goal, nav_msgs::Path* path) {
    if (!costmap_) {
      reject(PlanStatus::kNoMap, "no map received on " + map_sub_.getTopic() + " yet");
      return false;
    }
    const PlanResult r = planner_->plan(*costmap_, position(start), position(goal));
    const ros::Time stamp = ros::Time::now();
    publishMarkers(r, stamp);
    if (!r.ok()) {
      reject(r.status, r.message, &r);
      return false;
    }
    path->header.frame_id = global_frame_;
    path->header.stamp = stamp;
    path->poses.clear();
    for (size_t i = 0; i < r.path.size(); ++i) {
      // Pose 0 keeps the robot's yaw, the others the yaw of the segment arriving there, the last the goal's.
      double yaw = start.theta;
      if (i + 1 == r.path.size()) {
        yaw = goal.theta;
      } else if (i > 0) {
        yaw = std::atan2(r.path[i].y - r.path[i - 1].y, r.path[i].x - r.path[i - 1].x);
      }
      geometry_msgs::PoseStamped pose;
      pose.header = path->header;
      pose.pose = toPoseMsg({r.path[i].x, r.path[i].y, normalizeAngle(yaw)});
      path->poses.push_back(pose);
    }
    publishStatus(r, "", stamp);
    ROS_INFO_NAMED(kLog, "%zu vertices, %.2f m, %.2f ms, %zu nodes", r.path.size(), r.length, r.time_ms, r.nodes);
    return true;
  }

  void reject(PlanStatus status, const std::string& message, const PlanResult* r = nullptr) {
    ROS_ERROR_NAMED(kLog, "%s: %s", statusName(status), message.c_str());
    PlanResult failed;
    if (r != nullptr) failed = *r;
    failed.status = status;
    publishStatus(failed, message, ros::Time::now());
  }

  void publishStatus(const PlanResult& r, const std::string& message, const ros::Time& stamp) {
    tb3_fsr::PlannerStatus s;
    s.header.stamp = stamp;
    s.header.frame_id = global_frame_;
    s.code = static_cast<uint8_t>(r.status);
    s.message = message.empty() ? (r.ok() ? "ok" : r.message) : message;
    s.planner = planner_name_;
    s.planning_time_ms = r.time_ms;
    s.length = r.ok() ? r.length : 0.0;
    s.node_count = static_cast<uint32_t>(r.nodes);
    status_pub_.publish(s);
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
  std::unique_ptr<Planner> planner_;
  std::optional<Costmap> costmap_;
  ros::Publisher plan_pub_, costmap_pub_, markers_pub_, status_pub_;
  ros::Subscriber map_sub_, goal_sub_;
  ros::ServiceServer service_;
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

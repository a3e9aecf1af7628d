// navigator: owns each navigation goal's life, as move_base does for its users, on the ROS-free GoalLifecycle.
//   action move_base (move_base_msgs/MoveBaseAction): a new goal preempts the current one, cancel stops;
//          results SUCCEEDED, ABORTED or PREEMPTED with the reason as the status text; feedback: the robot pose
//   in:  /move_base_simple/goal (RViz's 2D Nav Goal; re-sent as an action goal, as move_base does),
//        /controller/status, /localization/status (LOST aborts), tf global_frame -> robot_frame,
//        /costmap + /costmap_updates (the planner's combined costmap), /costmap/moving, /safety/status
//   out: /navigator/plan (tb3_fsr/GoalPlan: the controllers' input, with the goal id), /plan (latched
//        nav_msgs/Path, the same plan for RViz and bags), /navigator/status (latched)
//        controller/cmd_vel (recovery manoeuvres only, through the collision monitor)
//   uses /planner/make_plan (tb3_fsr/MakePlan), /planner/clear_obstacles (tb3_fsr/ClearObstacles)
// A stop is an empty plan: the controller decelerates within the acceleration limits. Each check period the
// remaining plan is checked against the costmap; what to do about a blockage is tb3_fsr::BlockageHandler's.
// Parameters: config/navigator.yaml.
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <string>

#include <actionlib/server/action_server.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/Twist.h>
#include <map_msgs/OccupancyGridUpdate.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <nav_msgs/GridCells.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include "tb3_fsr/ClearObstacles.h"
#include "tb3_fsr/ControllerStatus.h"
#include "tb3_fsr/GoalPlan.h"
#include "tb3_fsr/LocalizationStatus.h"
#include "tb3_fsr/MakePlan.h"
#include "tb3_fsr/NavigatorStatus.h"
#include "tb3_fsr/PlannerStatus.h"
#include "tb3_fsr/SafetyStatus.h"
#include "tb3_fsr/common/burger.h"
#include "tb3_fsr/common/caps.h"
#include "tb3_fsr/common/path.h"
#include "tb3_fsr/navigation/blockage_handler.h"
#include "tb3_fsr/navigation/goal_lifecycle.h"
#include "tb3_fsr/navigation/mover_track.h"
#include "tb3_fsr/navigation/path_blockage.h"
#include "tb3_fsr/planning/planner.h"
#include "tb3_fsr/ros/conversions.h"
#include "tb3_fsr/ros/params.h"

namespace tb3_fsr {

namespace {

constexpr char kLog[] = "navigator";  // logger (ROS_*_NAMED)
constexpr int kPlanCalls = 3;          // /planner/make_plan calls per plan before "planner unavailable"
using MoveBaseServer = actionlib::ActionServer<move_base_msgs::MoveBaseAction>;

// GOAL_OCCUPIED, NO_PATH, ...: the PlannerStatus constant's name, from the planning core's status names.
std::string plannerCodeName(uint8_t code) {
  std::string name = statusName(static_cast<PlanStatus>(code));
  for (char& c : name) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return name == "UNKNOWN" ? "planner code " + std::to_string(code) : name;
}

BlockageParams loadBlockageParams(const ros::NodeHandle& pnh) {
  BlockageParams p;
  p.blocked_wait = nonNegativeParam(pnh, "obstacles/blocked_wait", p.blocked_wait);
  p.mover_stop_distance = nonNegativeParam(pnh, "obstacles/mover_stop_distance", p.mover_stop_distance);
  p.mover_waits = positiveIntParam(pnh, "obstacles/mover_waits", p.mover_waits);
  p.contact_wait = nonNegativeParam(pnh, "obstacles/contact_wait", p.contact_wait);
  p.max_recoveries = positiveIntParam(pnh, "obstacles/max_recoveries", p.max_recoveries);
  p.clear_radius = nonNegativeParam(pnh, "obstacles/clear_radius", p.clear_radius);
  p.back_off_distance = nonNegativeParam(pnh, "obstacles/back_off_distance", p.back_off_distance);
  p.back_off_speed = positiveParam(pnh, "obstacles/back_off_speed", p.back_off_speed);
  p.step_aside = nonNegativeParam(pnh, "obstacles/step_aside", p.step_aside);
  p.step_aside_speed = positiveParam(pnh, "obstacles/step_aside_speed", p.step_aside_speed);
  p.rotate_speed = positiveParam(pnh, "obstacles/rotate_speed", p.rotate_speed);
  p.settle_time = nonNegativeParam(pnh, "obstacles/settle_time", p.settle_time);
  p.safety_stop_limit = positiveParam(pnh, "obstacles/safety_stop_limit", p.safety_stop_limit);
  p.progress_reset = positiveParam(pnh, "obstacles/progress_reset", p.progress_reset);
  p.replan_interval = nonNegativeParam(pnh, "obstacles/replan_interval", p.replan_interval);
  p.stale_radius = nonNegativeParam(pnh, "obstacles/stale_radius", p.stale_radius);
  requireValid(pnh, validate(p));
  return p;
}

BlockageCheck loadBlockageCheck(const ros::NodeHandle& pnh) {
  BlockageCheck c;
  c.look_ahead = positiveParam(pnh, "obstacles/look_ahead", c.look_ahead);
  c.escape = nonNegativeParam(pnh, "obstacles/escape", c.escape);
  c.unknown_blocks = boolParam(pnh, "obstacles/unknown_blocks", c.unknown_blocks);
  c.keep_clearance = positiveParam(pnh, "obstacles/keep_clearance", c.keep_clearance);
  c.mover_clearance = nonNegativeParam(pnh, "obstacles/mover_clearance", c.mover_clearance);
  return c;
}

// The controllers' "no progress" failure (ProgressMonitor): the robot is stuck, a recovery may free it.
bool noProgress(const std::string& message) { return message.rfind("no progress", 0) == 0; }

}  // namespace

class NavigatorNode {
 public:
  NavigatorNode(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : tf_listener_(tf_buffer_),
        server_(nh, "move_base", [this](MoveBaseServer::GoalHandle h) { onGoal(h); },
                [this](MoveBaseServer::GoalHandle h) { onCancel(h); }, false) {
    global_frame_ = stringParam(pnh, "global_frame", "map");
    robot_frame_ = stringParam(pnh, "robot_frame", "base_footprint");
    tf_timeout_ = positiveParam(pnh, "tf_timeout", 0.5);
    planner_wait_ = positiveParam(pnh, "planner_wait", 10.0);
    const double feedback_rate = positiveParam(pnh, "feedback_rate", 5.0);
    obstacles_ = boolParam(pnh, "obstacles/enabled", true);
    check_ = loadBlockageCheck(pnh);
    blockage_ = BlockageHandler(loadBlockageParams(pnh));
    movers_.mover_radius = nonNegativeParam(pnh, "obstacles/mover_radius", movers_.mover_radius);
    movers_.yield_distance = nonNegativeParam(pnh, "obstacles/yield_distance", movers_.yield_distance);
    MoverTrackParams track;
    track.horizon = nonNegativeParam(pnh, "obstacles/approach_horizon", track.horizon);
    track.reach = nonNegativeParam(pnh, "obstacles/approach_reach", track.reach);
    mover_track_ = MoverTrack(track);
    robot_radius_ = positiveParam(pnh, "robot/radius", robot_radius_);
    manoeuvre_clearance_ = nonNegativeParam(pnh, "obstacles/manoeuvre_clearance", manoeuvre_clearance_);
    movers_.next_to = robot_radius_ + 0.35;
    const double check_rate = positiveParam(pnh, "obstacles/check_rate", 10.0);

    goal_plan_pub_ = nh.advertise<GoalPlan>("navigator/plan", 1, true);
    plan_pub_ = nh.advertise<nav_msgs::Path>("plan", 1, true);
    status_pub_ = nh.advertise<NavigatorStatus>("navigator/status", 10, true);
    // /move_base_simple/goal becomes an action goal on our own server (an empty id: the server makes one).
    action_goal_pub_ = nh.advertise<move_base_msgs::MoveBaseActionGoal>("move_base/goal", 1);
    simple_goal_sub_ = nh.subscribe("move_base_simple/goal", 1, &NavigatorNode::onSimpleGoal, this);
    controller_sub_ = nh.subscribe("controller/status", 20, &NavigatorNode::onController, this);
    localization_sub_ = nh.subscribe("localization/status", 10, &NavigatorNode::onLocalization, this);
    // Persistent: a replan pays neither a master lookup nor a new connection (tens of ms under load).
    make_plan_nh_ = nh;
    make_plan_ = nh.serviceClient<MakePlan>("planner/make_plan", true);
    timer_ = nh.createTimer(ros::Duration(1.0 / feedback_rate), &NavigatorNode::onTimer, this);
    if (obstacles_) {
      costmap_sub_ = nh.subscribe("costmap", 1, &NavigatorNode::onCostmap, this);
      update_sub_ = nh.subscribe("costmap_updates", 100, &NavigatorNode::onCostmapUpdate, this);
      moving_sub_ = nh.subscribe("costmap/moving", 2, &NavigatorNode::onMoving, this);
      safety_sub_ = nh.subscribe("safety/status", 10, &NavigatorNode::onSafety, this);
      clear_obstacles_ = nh.serviceClient<ClearObstacles>("planner/clear_obstacles");
      cmd_pub_ = nh.advertise<geometry_msgs::Twist>("controller/cmd_vel", 10);
      check_timer_ = nh.createTimer(ros::Duration(1.0 / check_rate), &NavigatorNode::onCheck, this);
    }
    server_.start();
    publishStatus();
    ROS_INFO_NAMED(kLog, "action move_base, plans from %s, goals in '%s'", make_plan_.getService().c_str(),
                   global_frame_.c_str());
  }

 private:
  void onSimpleGoal(const geometry_msgs::PoseStamped& goal) {
    move_base_msgs::MoveBaseActionGoal action_goal;
    action_goal.header.stamp = ros::Time::now();
    action_goal.goal.target_pose = goal;
    action_goal_pub_.publish(action_goal);
  }

  void onGoal(MoveBaseServer::GoalHandle handle) {
    const std::string id = handle.getGoalID().id;
    handle.setAccepted("accepted");
    handles_[id] = handle;
    ROS_INFO_NAMED(kLog, "goal %s", id.c_str());
    std::string reason;
    const std::optional<geometry_msgs::PoseStamped> goal = inGlobalFrame(handle.getGoal()->target_pose, reason);
    goal_msg_ = goal.value_or(geometry_msgs::PoseStamped());
    plan_stamp_ = ros::Time();
    if (!goal) return apply(life_.refuse(id, "INVALID_REQUEST: " + reason));
    apply(life_.accept(id, toPose2D(goal->pose)));
    plan(id);
  }

  void onCancel(MoveBaseServer::GoalHandle handle) {
    const std::string id = handle.getGoalID().id;
    apply(life_.cancel(id));
    // A goal that already ended has no handle left; any other is canceled as asked.
    if (auto it = handles_.find(id); it != handles_.end()) {
      it->second.setCanceled(move_base_msgs::MoveBaseResult(), "canceled");
      handles_.erase(it);
    }
  }

  // Plans from the robot's pose to the current goal and hands the plan to the controller. A goal the obstacle
  // layer alone blocks is a blockage from the start: the blockage handler recovers or aborts.
  void plan(const std::string& id) {
    std::vector<Pose2D> poses;
    std::string reason;
    bool obstacles_block = false;
    blockage_.reset();
    endManoeuvre();
    if (requestPlan(id, poses, reason, &obstacles_block)) return apply(life_.planned(poses));
    std::string pose_error;
    const std::optional<geometry_msgs::PoseStamped> pose = robotPose(pose_error);
    if (!obstacles_ || !obstacles_block || !pose) return apply(life_.abort(reason));
    const BlockageHandler::Situation s = situation(toPose2D(pose->pose));
    act(blockage_.stuck(ros::Time::now().toSec(), reason, s), s);
  }

  // A plan from the robot's pose to the current goal, or why not (planner status name and message), and
  // whether the obstacle layer alone is in the way.
  bool requestPlan(const std::string& id, std::vector<Pose2D>& poses, std::string& reason,
                   bool* obstacles_block = nullptr) {
    const std::optional<geometry_msgs::PoseStamped> start = robotPose(reason);
    if (!start) {
      reason = "INVALID_REQUEST: no start: " + reason;
      return false;
    }
    MakePlan srv;
    srv.request.goal_id = id;
    srv.request.start = *start;
    srv.request.goal = goal_msg_;
    // A call that fails in the transport (a connection dropped, the planner restarting) is tried again on a
    // new connection: a persistent client stays invalid once its connection is gone.
    for (int calls = 1;; ++calls) {
      if (!make_plan_.isValid()) {
        make_plan_ = make_plan_nh_.serviceClient<MakePlan>(make_plan_.getService(), true);
        planner_answered_ = false;
      }
      if (!planner_answered_ && !make_plan_.waitForExistence(ros::Duration(planner_wait_))) {
        reason = "planner unavailable: no service " + make_plan_.getService();
        return false;
      }
      planner_answered_ = make_plan_.call(srv);
      if (planner_answered_) break;
      if (calls == kPlanCalls) {
        reason = "planner unavailable: " + make_plan_.getService() + " failed (" + std::to_string(calls) + " calls)";
        return false;
      }
    }
    const PlannerStatus& status = srv.response.status;
    if (obstacles_block != nullptr) *obstacles_block = status.obstacles_block;
    if (status.code != PlannerStatus::OK) {
      reason = plannerCodeName(status.code) + ": " + status.message;
      return false;
    }
    poses.clear();
    for (const auto& p : srv.response.plan.poses) poses.push_back(toPose2D(p.pose));
    return true;
  }

  void onCostmap(const nav_msgs::OccupancyGrid& msg) {
    if (const std::string why = gridFromMsg(msg, caps::kMaxMapCells, costmap_); !why.empty()) {
      ROS_ERROR_NAMED(kLog, "costmap rejected: %s: no path checks until a good one", why.c_str());
      costmap_ = OccupancyGrid();
    }
  }

  void onCostmapUpdate(const map_msgs::OccupancyGridUpdate& u) {
    const long x1 = static_cast<long>(u.x) + u.width, y1 = static_cast<long>(u.y) + u.height;
    if (costmap_.empty() || x1 > costmap_.width || y1 > costmap_.height ||
        u.data.size() != static_cast<std::size_t>(u.width) * u.height) {
      ROS_WARN_THROTTLE_NAMED(5.0, kLog, "costmap update (%d, %d) %ux%u does not fit the costmap: ignored", u.x, u.y,
                              u.width, u.height);
      return;
    }
    for (uint32_t row = 0; row < u.height; ++row)
      std::copy_n(u.data.begin() + static_cast<long>(row) * u.width, u.width,
                  costmap_.data.begin() + static_cast<long>(u.y + row) * costmap_.width + u.x);
  }

  void onMoving(const nav_msgs::GridCells& msg) {
    moving_.clear();
    for (const auto& p : msg.cells) moving_.push_back({p.x, p.y});
    std::string reason;
    if (const std::optional<geometry_msgs::PoseStamped> pose = robotPose(reason))
      mover_track_.update(ros::Time::now().toSec(), moving_, position(toPose2D(pose->pose)));
  }

  void onSafety(const SafetyStatus& s) {
    const bool stopped = s.state == SafetyStatus::STOPPED;
    if (stopped && !safety_stopped_) safety_since_ = ros::Time::now().toSec();
    safety_stopped_ = stopped;
  }

  // Where the robot stands against the costmap: the path check and what the handler needs with it.
  BlockageHandler::Situation situation(const Pose2D& robot) const {
    BlockageHandler::Situation s;
    s.robot = position(robot);
    std::vector<Point2D> route;
    for (const Pose2D& p : life_.plan()) route.push_back(position(p));
    s.blockage = findBlockage(costmap_, s.robot, route, check_, moving_);
    const MovingMarks marks = findMovingMarks(moving_, robot, route, s.blockage, movers_);
    s.moving = marks.at_blockage;
    s.mover_close_ahead = marks.close_ahead;
    s.mover_ahead_at = marks.nearest_ahead;
    const double now = ros::Time::now().toSec();
    if (const std::optional<Point2D> coming = mover_track_.approaching(now)) {
      s.mover_approaching = true;
      s.mover_approaching_at = *coming;
    }
    s.safety_stopped = safety_stopped_;
    s.safety_stopped_since = safety_since_;
    s.remaining = life_.distanceRemaining(s.robot);
    // Backing off: the footprint where it would end must meet no obstacle cell of the costmap.
    const double back = blockage_.params().back_off_distance;
    s.can_back_off = footprintFree({robot.x - back * std::cos(robot.theta), robot.y - back * std::sin(robot.theta)});
    // A mover right next to the robot (it ran into it): the sides off its line.
    s.heading = robot.theta;
    if (marks.next_to_robot) {
      s.mover_near_robot = true;
      s.mover_at = marks.next_to_at;
      s.mover_walks_past = mover_track_.walksNow(now);
      s.mover_line = stepAsideLine(s.robot, s.mover_at, mover_track_.walking(now));
      for (int side : {1, -1})
        (side > 0 ? s.left_free : s.right_free) =
            footprintFree(stepAsideTarget(s.robot, s.mover_at, s.mover_line, side, blockage_.params().step_aside));
    }
    return s;
  }

  // The footprint at p, with manoeuvre_clearance round it, meets no obstacle cell (nor unknown, nor off the map).
  bool footprintFree(const Point2D& p) const {
    return discFree(costmap_, p, robot_radius_ + manoeuvre_clearance_);
  }

  void onCheck(const ros::TimerEvent&) {
    const double now = ros::Time::now().toSec();
    if (manoeuvre_end_ > 0.0) {
      if (now < manoeuvre_end_) {
        publishTwist(now < manoeuvre_end_ - manoeuvre_.then_duration ? manoeuvre_.twist : manoeuvre_.then);
        return;
      }
      publishTwist({});
      manoeuvre_end_ = 0.0;
      blockage_.manoeuvreDone(now);
    }
    // While DRIVING; while PLANNING only to go on with a recovery from a goal blocked from the start.
    const bool planning_recovery = life_.state() == GoalState::kPlanning &&
                                   blockage_.phase() != BlockageHandler::Phase::kDriving;
    if ((life_.state() != GoalState::kDriving && !planning_recovery) || costmap_.empty()) return;
    std::string reason;
    const std::optional<geometry_msgs::PoseStamped> pose = robotPose(reason);
    if (!pose) return;
    const BlockageHandler::Situation s = situation(toPose2D(pose->pose));
    act(blockage_.update(now, s), s);
  }

  // Carries out what the blockage handler asks: stop first, then the layer, the manoeuvre, the plan or the end.
  void act(const BlockageAction& a, const BlockageHandler::Situation& s) {
    const double now = ros::Time::now().toSec();
    if (a.abort) return apply(life_.abort(a.reason));
    if (a.stop) apply(life_.hold(a.reason));
    if (!a.reason.empty()) apply(life_.note(a.reason));  // also while PLANNING, when hold has nothing to stop
    if (!a.reason.empty()) ROS_INFO_NAMED(kLog, "goal %s: %s", life_.goalId().c_str(), a.reason.c_str());
    if (a.clear_obstacles) {
      ClearObstacles srv;
      srv.request.x = s.robot.x;
      srv.request.y = s.robot.y;
      srv.request.radius = blockage_.params().clear_radius;
      if (!clear_obstacles_.call(srv))
        ROS_WARN_NAMED(kLog, "%s failed: the obstacle layer is not cleared", clear_obstacles_.getService().c_str());
    }
    if (a.manoeuvre) {
      manoeuvre_ = a.motion;
      manoeuvre_end_ = now + a.motion.duration + a.motion.then_duration;
      publishTwist(manoeuvre_.twist);
    }
    if (a.replan) {
      std::vector<Pose2D> poses;
      std::string why;
      const ros::WallTime start = ros::WallTime::now();
      bool obstacles_block = false;
      const bool ok = requestPlan(life_.goalId(), poses, why, &obstacles_block);
      replan_ms_ = (ros::WallTime::now() - start).toSec() * 1e3;
      if (ok && life_.state() == GoalState::kPlanning) {
        apply(life_.planned(poses));
      } else if (ok) {
        apply(life_.replanned(poses, a.reason + ": a plan of " + std::to_string(poses.size()) + " poses"));
      } else {
        ROS_WARN_NAMED(kLog, "goal %s: no plan (%s)", life_.goalId().c_str(), why.c_str());
      }
      act(blockage_.planResult(now, ok, why, s, why.rfind("START_OCCUPIED", 0) == 0), s);
      return;
    }
  }

  void publishTwist(const Twist2D& t) {
    geometry_msgs::Twist msg;
    msg.linear.x = t.v;
    msg.angular.z = t.omega;
    cmd_pub_.publish(msg);
  }

  // A new goal, a cancel or an end: no manoeuvre goes on.
  void endManoeuvre() {
    if (manoeuvre_end_ > 0.0) publishTwist({});
    manoeuvre_end_ = 0.0;
  }

  void onController(const ControllerStatus& s) {
    // Stuck: a recovery rather than the end of the goal.
    if (obstacles_ && s.state == ControllerStatus::FAILED && noProgress(s.message) && s.goal_id == life_.goalId() &&
        life_.state() == GoalState::kDriving && !costmap_.empty()) {
      std::string reason;
      if (const std::optional<geometry_msgs::PoseStamped> pose = robotPose(reason)) {
        const BlockageHandler::Situation situ = situation(toPose2D(pose->pose));
        const BlockageAction a = blockage_.stuck(ros::Time::now().toSec(), "controller: " + s.message, situ);
        if (a.stop || a.abort) return act(a, situ);
      }
    }
    if (s.state == ControllerStatus::GOAL_REACHED || s.state == ControllerStatus::FAILED)
      apply(life_.controllerEnded(s.goal_id, s.state == ControllerStatus::GOAL_REACHED, s.message));
  }

  // The localizer's hook (issue 13): a lost pose ends the goal and stops the robot.
  void onLocalization(const LocalizationStatus& s) {
    if (s.state == LocalizationStatus::LOST) apply(life_.abort("localization lost: " + s.message));
  }

  void onTimer(const ros::TimerEvent&) {
    if (!life_.active()) return;
    std::string reason;
    if (const std::optional<geometry_msgs::PoseStamped> pose = robotPose(reason)) {
      if (auto it = handles_.find(life_.goalId()); it != handles_.end()) {
        move_base_msgs::MoveBaseFeedback feedback;
        feedback.base_position = *pose;
        it->second.publishFeedback(feedback);
      }
    }
    publishStatus();
  }

  // Carries out a transition: the robot first (a stop must not wait), then the results, then the status.
  void apply(const Transition& t) {
    if (!t.ended.empty() && t.ended.back().goal_id == life_.goalId()) endManoeuvre();
    if (t.robot == Transition::Robot::kDrive) {
      plan_stamp_ = publishPlan(life_.plan());
    } else if (t.robot == Transition::Robot::kStop) {
      publishPlan({});
    }
    for (const GoalEnd& e : t.ended) finish(e);
    if (t.changed) publishStatus();
  }

  void finish(const GoalEnd& e) {
    if (e.state == GoalState::kSucceeded)
      ROS_INFO_NAMED(kLog, "goal %s SUCCEEDED: %s", e.goal_id.c_str(), e.message.c_str());
    else
      ROS_WARN_NAMED(kLog, "goal %s %s: %s", e.goal_id.c_str(), toString(e.state), e.message.c_str());
    if (e.goal_id != life_.goalId()) {
      // An older goal (preempted): its last word on /navigator/status before the current goal's.
      NavigatorStatus s;
      s.header.stamp = ros::Time::now();
      s.header.frame_id = global_frame_;
      s.goal_id = e.goal_id;
      s.state = static_cast<uint8_t>(e.state);
      s.message = e.message;
      status_pub_.publish(s);
    }
    auto it = handles_.find(e.goal_id);
    if (it == handles_.end()) return;
    const move_base_msgs::MoveBaseResult result;
    if (e.state == GoalState::kSucceeded) {
      it->second.setSucceeded(result, e.message);
    } else if (e.state == GoalState::kAborted) {
      it->second.setAborted(result, e.message);
    } else {
      it->second.setCanceled(result, e.message);  // an active goal canceled: PREEMPTED
    }
    handles_.erase(it);
  }

  // Publishes a plan for the current goal (empty: stop) on both plan topics; returns its stamp. Stamps grow
  // strictly, so that two plans in one clock tick stay two plans (controllers run each stamp once).
  ros::Time publishPlan(const std::vector<Pose2D>& poses) {
    ros::Time stamp = ros::Time::now();
    if (stamp <= last_plan_stamp_) stamp = last_plan_stamp_ + ros::Duration(0, 1);
    last_plan_stamp_ = stamp;
    GoalPlan msg;
    msg.goal_id = life_.goalId();
    msg.path.header.frame_id = global_frame_;
    msg.path.header.stamp = stamp;
    for (const Pose2D& p : poses) {
      geometry_msgs::PoseStamped pose;
      pose.header = msg.path.header;
      pose.pose = toPoseMsg(p);
      msg.path.poses.push_back(pose);
    }
    goal_plan_pub_.publish(msg);
    plan_pub_.publish(msg.path);
    return stamp;
  }

  void publishStatus() {
    NavigatorStatus s;
    s.header.stamp = ros::Time::now();
    s.header.frame_id = global_frame_;
    s.goal_id = life_.goalId();
    s.state = static_cast<uint8_t>(life_.state());
    s.message = life_.message();
    s.goal = goal_msg_;
    s.plan_stamp = plan_stamp_;
    s.replans = static_cast<uint32_t>(blockage_.replans());
    s.recoveries = static_cast<uint32_t>(blockage_.recoveries());
    s.replan_ms = replan_ms_;
    std::string reason;
    if (const std::optional<geometry_msgs::PoseStamped> pose = robotPose(reason))
      s.distance_remaining = life_.distanceRemaining(position(toPose2D(pose->pose)));
    status_pub_.publish(s);
  }

  // The goal in the global frame (the latest transform, as move_base does), or why not.
  std::optional<geometry_msgs::PoseStamped> inGlobalFrame(const geometry_msgs::PoseStamped& goal,
                                                          std::string& reason) {
    Pose2D planar;
    if (const std::string why = poseFromMsg(goal.pose, planar); !why.empty()) {
      reason = "goal: " + why;
      return std::nullopt;
    }
    geometry_msgs::PoseStamped out = goal;
    out.pose.orientation = quaternionFromYaw(planar.theta);  // normalised
    out.header.stamp = ros::Time();
    if (!goal.header.frame_id.empty() && goal.header.frame_id != global_frame_) {
      try {
        out = tf_buffer_.transform(out, global_frame_, ros::Duration(tf_timeout_));
      } catch (const tf2::TransformException& e) {
        reason =
            "cannot transform the goal from '" + goal.header.frame_id + "' to '" + global_frame_ + "': " + e.what();
        return std::nullopt;
      }
    }
    out.header.frame_id = global_frame_;
    out.header.stamp = ros::Time::now();
    return out;
  }

  std::optional<geometry_msgs::PoseStamped> robotPose(std::string& reason) {
    geometry_msgs::TransformStamped tf;
    try {
      tf = tf_buffer_.lookupTransform(global_frame_, robot_frame_, ros::Time(0), ros::Duration(tf_timeout_));
    } catch (const tf2::TransformException& e) {
      reason = "no transform " + global_frame_ + " -> " + robot_frame_ + ": " + e.what();
      return std::nullopt;
    }
    geometry_msgs::PoseStamped pose;
    pose.header = tf.header;
    pose.pose.position.x = tf.transform.translation.x;
    pose.pose.position.y = tf.transform.translation.y;
    pose.pose.position.z = tf.transform.translation.z;
    pose.pose.orientation = tf.transform.rotation;
    return pose;
  }

  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  MoveBaseServer server_;
  GoalLifecycle life_;
  std::map<std::string, MoveBaseServer::GoalHandle> handles_;  // goals accepted and not yet ended
  std::string global_frame_, robot_frame_;
  double tf_timeout_ = 0.5, planner_wait_ = 10.0;
  geometry_msgs::PoseStamped goal_msg_;  // the current goal in the global frame
  ros::Time plan_stamp_, last_plan_stamp_;
  // Obstacles the map does not have (issue 14).
  bool obstacles_ = true;
  BlockageCheck check_;
  BlockageHandler blockage_;
  MoverCheck movers_;
  MoverTrack mover_track_;  // which way the mover nearest the robot walks, and whether it walks into the robot
  double robot_radius_ = burger::kRadius;
  double manoeuvre_clearance_ = 0.05;  // m between the footprint and obstacles where a back-off or a step ends
  OccupancyGrid costmap_;                 // /costmap with its updates
  std::vector<Point2D> moving_;           // /costmap/moving
  bool safety_stopped_ = false;
  double safety_since_ = 0.0;
  Manoeuvre manoeuvre_;
  double manoeuvre_end_ = 0.0;            // s; 0: none going on
  double replan_ms_ = 0.0;
  ros::Publisher goal_plan_pub_, plan_pub_, status_pub_, action_goal_pub_, cmd_pub_;
  ros::Subscriber simple_goal_sub_, controller_sub_, localization_sub_, costmap_sub_, update_sub_, moving_sub_,
      safety_sub_;
  ros::NodeHandle make_plan_nh_;   // makes the make_plan client again when its connection is lost
  ros::ServiceClient make_plan_, clear_obstacles_;
  bool planner_answered_ = false;  // the persistent make_plan connection is up: no waitForExistence
  ros::Timer timer_, check_timer_;
};

}  // namespace tb3_fsr

int main(int argc, char** argv) {
  ros::init(argc, argv, "navigator");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  ros::Time::waitForValid();  // simulated time: no status or plan stamped 0
  try {
    tb3_fsr::NavigatorNode node(nh, pnh);
    ros::spin();
  } catch (const tb3_fsr::ParamError& e) {
    ROS_FATAL_NAMED(tb3_fsr::kLog, "invalid parameter: %s", e.what());
    return 1;
  }
  return 0;
}

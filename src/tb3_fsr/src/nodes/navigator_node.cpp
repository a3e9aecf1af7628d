// navigator: owns each navigation goal's life, as move_base does for its users, on the ROS-free GoalLifecycle.
//   action move_base (move_base_msgs/MoveBaseAction): a new goal preempts the current one, cancel stops;
//          results SUCCEEDED, ABORTED or PREEMPTED with the reason as the status text; feedback: the robot pose
//   in:  /move_base_simple/goal (RViz's 2D Nav Goal; re-sent as an action goal, as move_base does),
//        /controller/status, /localization/status (LOST aborts), tf global_frame -> robot_frame
//   out: /navigator/plan (tb3_fsr/GoalPlan: the controllers' input, with the goal id), /plan (latched
//        nav_msgs/Path, the same plan for RViz and bags), /navigator/status (latched)
//   uses /planner/make_plan (tb3_fsr/MakePlan)
// A stop is an empty plan: the controller decelerates within the acceleration limits. Parameters:
// config/navigator.yaml.
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <string>

#include <actionlib/server/action_server.h>
#include <geometry_msgs/PoseStamped.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include "tb3_fsr/ControllerStatus.h"
#include "tb3_fsr/GoalPlan.h"
#include "tb3_fsr/LocalizationStatus.h"
#include "tb3_fsr/MakePlan.h"
#include "tb3_fsr/NavigatorStatus.h"
#include "tb3_fsr/PlannerStatus.h"
#include "tb3_fsr/navigation/goal_lifecycle.h"
#include "tb3_fsr/planning/planner.h"
#include "tb3_fsr/ros/conversions.h"
#include "tb3_fsr/ros/params.h"

namespace tb3_fsr {

namespace {

constexpr char kLog[] = "navigator";  // logger (ROS_*_NAMED)
using MoveBaseServer = actionlib::ActionServer<move_base_msgs::MoveBaseAction>;

// GOAL_OCCUPIED, NO_PATH, ...: the PlannerStatus constant's name, from the planning core's status names.
std::string plannerCodeName(uint8_t code) {
  std::string name = statusName(static_cast<PlanStatus>(code));
  for (char& c : name) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return name == "UNKNOWN" ? "planner code " + std::to_string(code) : name;
}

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

    goal_plan_pub_ = nh.advertise<GoalPlan>("navigator/plan", 1, true);
    plan_pub_ = nh.advertise<nav_msgs::Path>("plan", 1, true);
    status_pub_ = nh.advertise<NavigatorStatus>("navigator/status", 10, true);
    // /move_base_simple/goal becomes an action goal on our own server (an empty id: the server makes one).
    action_goal_pub_ = nh.advertise<move_base_msgs::MoveBaseActionGoal>("move_base/goal", 1);
    simple_goal_sub_ = nh.subscribe("move_base_simple/goal", 1, &NavigatorNode::onSimpleGoal, this);
    controller_sub_ = nh.subscribe("controller/status", 20, &NavigatorNode::onController, this);
    localization_sub_ = nh.subscribe("localization/status", 10, &NavigatorNode::onLocalization, this);
    make_plan_ = nh.serviceClient<MakePlan>("planner/make_plan");
    timer_ = nh.createTimer(ros::Duration(1.0 / feedback_rate), &NavigatorNode::onTimer, this);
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

  // Plans from the robot's pose to the current goal and hands the plan to the controller.
  void plan(const std::string& id) {
    std::string reason;
    const std::optional<geometry_msgs::PoseStamped> start = robotPose(reason);
    if (!start) return apply(life_.abort("INVALID_REQUEST: no start: " + reason));
    if (!make_plan_.waitForExistence(ros::Duration(planner_wait_)))
      return apply(life_.abort("planner unavailable: no service " + make_plan_.getService()));
    MakePlan srv;
    srv.request.goal_id = id;
    srv.request.start = *start;
    srv.request.goal = goal_msg_;
    if (!make_plan_.call(srv)) return apply(life_.abort("planner unavailable: " + make_plan_.getService() + " failed"));
    const PlannerStatus& status = srv.response.status;
    if (status.code != PlannerStatus::OK)
      return apply(life_.abort(plannerCodeName(status.code) + ": " + status.message));
    std::vector<Pose2D> poses;
    for (const auto& p : srv.response.plan.poses) poses.push_back(toPose2D(p.pose));
    apply(life_.planned(poses));
  }

  void onController(const ControllerStatus& s) {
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
  ros::Publisher goal_plan_pub_, plan_pub_, status_pub_, action_goal_pub_;
  ros::Subscriber simple_goal_sub_, controller_sub_, localization_sub_;
  ros::ServiceClient make_plan_;
  ros::Timer timer_;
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

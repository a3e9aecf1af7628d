#include "tb3_fsr/navigation/goal_lifecycle.h"

#include "tb3_fsr/common/path.h"

namespace tb3_fsr {

const char* toString(GoalState s) {
  switch (s) {
    case GoalState::kIdle: return "IDLE";
    case GoalState::kPlanning: return "PLANNING";
    case GoalState::kDriving: return "DRIVING";
    case GoalState::kSucceeded: return "SUCCEEDED";
    case GoalState::kAborted: return "ABORTED";
    case GoalState::kPreempted: return "PREEMPTED";
  }
  return "UNKNOWN";
}

void GoalLifecycle::enter(GoalState state, const std::string& message, Transition& t) {
  state_ = state;
  message_ = message;
  t.changed = true;
}

void GoalLifecycle::end(GoalState state, const std::string& message, bool stop, Transition& t) {
  enter(state, message, t);
  t.ended.push_back({goal_id_, state, message});
  if (stop && !driving_id_.empty()) {
    t.robot = Transition::Robot::kStop;
    driving_id_.clear();
  }
}

Transition GoalLifecycle::accept(const std::string& goal_id, const Pose2D& goal) {
  Transition t;
  // No stop: the robot drives the old plan until the new one replaces it.
  if (active()) end(GoalState::kPreempted, "preempted by goal " + goal_id, false, t);
  goal_id_ = goal_id;
  goal_ = goal;
  have_goal_ = true;
  plan_.clear();
  enter(GoalState::kPlanning, "planning", t);
  return t;
}

Transition GoalLifecycle::refuse(const std::string& goal_id, const std::string& reason) {
  Transition t;
  if (active()) end(GoalState::kPreempted, "preempted by goal " + goal_id, false, t);
  goal_id_ = goal_id;
  have_goal_ = false;
  plan_.clear();
  end(GoalState::kAborted, reason, true, t);
  return t;
}

Transition GoalLifecycle::planned(const std::vector<Pose2D>& plan) {
  if (state_ != GoalState::kPlanning) return {};
  if (plan.empty()) return abort("the planner returned an empty plan");
  Transition t;
  plan_ = plan;
  driving_id_ = goal_id_;
  enter(GoalState::kDriving, "driving a plan of " + std::to_string(plan.size()) + " poses", t);
  t.robot = Transition::Robot::kDrive;
  return t;
}

Transition GoalLifecycle::replanned(const std::vector<Pose2D>& plan, const std::string& message) {
  if (state_ != GoalState::kDriving) return {};
  if (plan.empty()) return abort("the planner returned an empty plan");
  Transition t;
  plan_ = plan;
  driving_id_ = goal_id_;
  enter(GoalState::kDriving, message, t);
  t.robot = Transition::Robot::kDrive;
  return t;
}

Transition GoalLifecycle::hold(const std::string& message) {
  Transition t;
  if (state_ != GoalState::kDriving) return t;
  enter(GoalState::kDriving, message, t);
  if (!driving_id_.empty()) {
    t.robot = Transition::Robot::kStop;
    driving_id_.clear();
  }
  return t;
}

Transition GoalLifecycle::note(const std::string& message) {
  Transition t;
  if (active() && message != message_) enter(state_, message, t);
  return t;
}

Transition GoalLifecycle::abort(const std::string& reason) {
  Transition t;
  if (active()) end(GoalState::kAborted, reason, true, t);
  return t;
}

Transition GoalLifecycle::cancel(const std::string& goal_id) {
  Transition t;
  if (goal_id == goal_id_ && active()) end(GoalState::kPreempted, "canceled", true, t);
  return t;
}

Transition GoalLifecycle::controllerEnded(const std::string& goal_id, bool reached, const std::string& message) {
  Transition t;
  if (goal_id.empty()) return t;
  if (goal_id == driving_id_) driving_id_.clear();  // the controller has stopped by itself
  if (goal_id == goal_id_ && state_ == GoalState::kDriving) {
    if (reached) {
      end(GoalState::kSucceeded, message, false, t);
    } else {
      end(GoalState::kAborted, "controller FAILED: " + message, false, t);
    }
  }
  return t;
}

double GoalLifecycle::distanceRemaining(const Point2D& robot) const {
  if (!have_goal_) return 0.0;
  if (state_ != GoalState::kDriving) return distance(robot, position(goal_));
  std::vector<Point2D> route;
  route.reserve(plan_.size());
  for (const Pose2D& p : plan_) route.push_back(position(p));
  return remainingLength(robot, route);
}

}  // namespace tb3_fsr

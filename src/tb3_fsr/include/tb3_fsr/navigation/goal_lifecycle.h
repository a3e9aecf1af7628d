// The life of navigation goals, as move_base's action users know it (ROS-free; the navigator node feeds it
// events and carries out what each returns). One goal is current at a time:
//
//   accept ──> PLANNING ──planned──> DRIVING ──controller reached──> SUCCEEDED
//                  │                    ├──controller failed──────> ABORTED "controller FAILED: ..."
//                  └──abort(reason)─────┴──abort(reason)──────────> ABORTED (planner status, localization lost,
//                                       │                                    blocked: the reason as given)
//   a newer goal (accepted or refused), cancel ──────────────────> PREEMPTED
//
// Stopping is never a goal's state of its own: when a goal ends while the robot drives one of our plans, the
// transition asks for a stop (an empty plan: the controller decelerates within the acceleration limits). A
// newer goal does not stop the robot: the old plan is driven until the new one replaces it, so the robot goes
// on toward the new goal without halting; only a newer goal that is refused or fails to plan stops it. While
// DRIVING, a plan round an obstacle replaces the current one the same way (replanned), and the robot may be
// held (hold: stopped, still DRIVING) while it waits for the way to clear or recovers (BlockageHandler).
#pragma once

#include <string>
#include <vector>

#include "tb3_fsr/common/pose.h"

namespace tb3_fsr {

// Same numbering as tb3_fsr/NavigatorStatus.
enum class GoalState { kIdle = 0, kPlanning = 1, kDriving = 2, kSucceeded = 3, kAborted = 4, kPreempted = 5 };
const char* toString(GoalState state);
inline bool isActive(GoalState s) { return s == GoalState::kPlanning || s == GoalState::kDriving; }

// A goal that ended: report it to the action client (SUCCEEDED, ABORTED or PREEMPTED, with the text).
struct GoalEnd {
  std::string goal_id;
  GoalState state = GoalState::kIdle;
  std::string message;
};

// What the node must do after an event.
struct Transition {
  enum class Robot { kNone, kDrive, kStop };
  std::vector<GoalEnd> ended;  // goals that ended with this event, oldest first
  Robot robot = Robot::kNone;  // kDrive: send plan() for the current goal; kStop: send an empty plan
  bool changed = false;        // the current goal's state or message changed
};

class GoalLifecycle {
 public:
  // A new goal, valid and in the global frame: the current one (if active) is PREEMPTED; the new one plans.
  Transition accept(const std::string& goal_id, const Pose2D& goal);
  // A new goal refused before planning (bad orientation, unknown frame): the current one is PREEMPTED, the
  // new one ABORTED with `reason`, and the robot stops.
  Transition refuse(const std::string& goal_id, const std::string& reason);
  // The current goal's plan (planning succeeded): DRIVING.
  Transition planned(const std::vector<Pose2D>& plan);
  // The current goal ends ABORTED with `reason` (planner failure, localization lost, blocked); stop.
  Transition abort(const std::string& reason);
  // A cancel request for `goal_id`: PREEMPTED and stop if it is the current, active goal.
  Transition cancel(const std::string& goal_id);
  // A new plan for the current DRIVING goal (replanned round an obstacle): it replaces the old one at once,
  // without a stop.
  Transition replanned(const std::vector<Pose2D>& plan, const std::string& message);
  // The robot stops, the goal stays DRIVING (waiting for the way to clear, recovering).
  Transition hold(const std::string& message);
  // The current, active goal's status message changes, nothing else.
  Transition note(const std::string& message);
  // The controller reports the end of the plan of `goal_id`: reached (SUCCEEDED) or failed (ABORTED).
  Transition controllerEnded(const std::string& goal_id, bool reached, const std::string& message);

  const std::string& goalId() const { return goal_id_; }
  GoalState state() const { return state_; }
  bool active() const { return isActive(state_); }
  const std::string& message() const { return message_; }
  const Pose2D& goal() const { return goal_; }
  const std::vector<Pose2D>& plan() const { return plan_; }
  // The goal whose plan the controller may still be driving (empty once stopped or ended).
  const std::string& drivingGoalId() const { return driving_id_; }
  // From `robot`: along the plan while DRIVING (from its point nearest the robot), straight to the goal
  // otherwise.
  double distanceRemaining(const Point2D& robot) const;

 private:
  // Ends the current goal in `state`, appending it to t.ended; with `stop`, stops the robot if it drives a
  // plan of ours.
  void end(GoalState state, const std::string& message, bool stop, Transition& t);
  void enter(GoalState state, const std::string& message, Transition& t);

  std::string goal_id_;
  GoalState state_ = GoalState::kIdle;
  std::string message_ = "no goal yet";
  Pose2D goal_;
  bool have_goal_ = false;  // false for a goal refused before it was known in the global frame
  std::vector<Pose2D> plan_;
  std::string driving_id_;
};

}  // namespace tb3_fsr

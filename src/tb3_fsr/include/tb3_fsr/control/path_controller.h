// The mission logic both controllers share: take a plan, drive it, finish with posture regulation on the goal,
// report state. A derived controller supplies only how it drives the route (waypoint posture regulation or
// I/O linearization tracking); this class owns the final approach, the goal test, the timeouts, the velocity
// and acceleration limiters on every command, the step counters and the "one zero command, then silence" rule.
//
// Tracking: without progress along the route for progress.timeout (progress_monitor.h) the plan FAILs with
// "no progress for N s at (x, y)" (a robot pushing against an obstacle, a drive that does not answer).
//
// Final approach (both controllers): when the route is done the robot is near the goal (within the switching
// tolerance); the book's posture law regulates the full goal pose until the position error <= goal.position
// and the heading error <= goal.heading; then it commands zero, and once that has taken effect (the measured
// velocity within `rest` for rest.duration) with the errors still within tolerance the goal is reached (GOAL_REACHED); out of
// tolerance again it goes on correcting. A robot still turning when the goal is declared ends off by what it
// turns while it stops. final_approach_timeout ends it in FAILED, with the errors in the message. Starting
// close keeps the law's manoeuvre small: its paths scale with rho. Once the position is within tolerance, a
// turn on the spot removes what is left of the heading error: there the law's gamma is the direction of a
// sub-millimetre residual, and its omega = k2 gamma spins the robot towards it (measured in the simulator:
// 1.3 deg of extra turn in the one step before the zero command; and with the seed gains rho reaches the
// 1e-16 m resolution of map coordinates before the slow heading mode settles).
//
// Acceleration: every command changes from the last one within `accel` (limitAcceleration), and the turns on
// the spot brake along a curve within turn_acceleration, so the limiter never cuts a braking turn short
// (which would overshoot the heading). The final turn follows a rest-to-rest profile of the heading (at
// turn_acceleration, up to kFinalTurnSpeedShare of the top turn rate) with turn_gain feedback on the error
// to it: it ends when the profile does, where feedback alone would take ln(e / turn_tolerance) / turn_gain
// (1 s from 11 deg to 0.2 deg at gain 4) in its exponential tail.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "tb3_fsr/common/kinematics.h"
#include "tb3_fsr/common/limits.h"
#include "tb3_fsr/common/pose.h"
#include "tb3_fsr/control/posture_regulation.h"
#include "tb3_fsr/control/progress_monitor.h"
#include "tb3_fsr/control/trapezoidal_profile.h"

namespace tb3_fsr {

// Same numbering as tb3_fsr/ControllerStatus.
enum class ControllerState { kIdle = 0, kTracking = 1, kFinalApproach = 2, kGoalReached = 3, kFailed = 4 };
const char* toString(ControllerState state);

struct GoalTolerance {
  double position = 0.005;          // m
  double heading = M_PI / 180.0;    // rad
};

// The robot is at rest when its measured velocity stays within these for `duration`.
struct RestTolerance {
  double linear = 0.002;   // m/s
  double angular = 0.01;   // rad/s
  double duration = 0.05;  // s
};

struct PathControllerParams {
  PostureGains final_gains;             // posture law of the final approach
  GoalTolerance goal;
  double turn_gain = 4.0;               // rad/s per rad of heading error, turns on the spot
  double turn_tolerance = 0.2 * M_PI / 180.0;  // rad: turns on the spot (vertices, final heading) end below it
  double turn_acceleration = 3.0;       // rad/s^2 turns on the spot brake with (<= accel.max_angular)
  double final_approach_timeout = 60.0; // s of final approach before FAILED
  double max_time_gap = 0.1;            // s; a longer gap between steps (stale pose) stops the clocks
  ProgressParams progress;              // TRACKING without progress for progress.timeout: FAILED
  RestTolerance rest;                   // GOAL_REACHED needs the robot at rest
  VelocityLimits limits;
  AccelerationLimits accel;
};

// Empty when valid, else what is wrong.
std::string validate(const PathControllerParams& params);

// What one control step aimed at (tb3_fsr/ControllerReference).
struct ControlReference {
  Pose2D pose;                 // robot pose used for this step
  Pose2D desired;              // desired pose: current waypoint, goal, or the trajectory's axle pose
  Point2D b_point;             // point B (tracking), the robot position otherwise
  Point2D b_reference;         // y_d (tracking), the desired position otherwise
  Point2D b_reference_velocity;
  PolarError polar;            // with respect to `desired`
  double position_error = 0.0; // m, |p - p_d|
  double heading_error = 0.0;  // rad, theta - theta_d
  double b_error = 0.0;        // m, |y - y_d|
};

struct ControlOutput {
  Twist2D command;              // limited and finite; zero when not driving
  bool publish = false;         // false: stay silent (idle, or after the one zero command)
  bool limited = false;         // a limiter (velocity or acceleration) scaled this command
  bool pose_invalid = false;    // the pose was not finite: zero command, nothing advanced
  bool stepped = false;         // a control step ran: `reference` is filled
  bool state_changed = false;
  ControllerState state = ControllerState::kIdle;
  ControlReference reference;
};

class PathController {
 public:
  PathController(std::string name, const PathControllerParams& params);
  virtual ~PathController() = default;

  // Starts a plan from the robot's pose (time t, s). An empty plan stops (IDLE): the next steps slow the
  // commands down to zero within the acceleration limits, the last one zero. A plan with a non-finite pose
  // fails: the next step sends one zero command.
  void setPlan(const std::vector<Pose2D>& plan, const Pose2D& pose, double t);
  // Ends the current plan in FAILED with `reason` (one zero command follows).
  void fail(const std::string& reason);
  // One control step with the robot's pose and measured velocity (odometry) at time t (s).
  ControlOutput step(const Pose2D& pose, const Twist2D& velocity, double t);
  // The robot was sent a zero command outside step() (the node held it on a stale pose): the next commands
  // start again from rest.
  void hold() { last_command_ = {}; }

  const std::string& name() const { return name_; }
  ControllerState state() const { return state_; }
  bool active() const { return state_ == ControllerState::kTracking || state_ == ControllerState::kFinalApproach; }
  const std::string& message() const { return message_; }
  std::size_t steps() const { return steps_; }
  std::size_t limitedSteps() const { return limited_steps_; }
  double lowerBoundTime() const { return lower_bound_time_; }
  // Index in the plan of the pose driven to now.
  std::size_t waypointIndex() const { return waypoint_index_; }
  const Pose2D& goal() const { return goal_; }
  // Errors to the goal at the last step (position m, heading rad).
  double goalPositionError() const { return goal_position_error_; }
  double goalHeadingError() const { return goal_heading_error_; }
  const PathControllerParams& params() const { return params_; }

 protected:
  // What a derived controller returns for one step along the route: its command and what it aimed at. The
  // base adds the pose and the errors to `desired` (ControlReference), limits the command and moves on to the
  // final approach or FAILED.
  struct RouteStep {
    Twist2D command;              // unlimited
    bool done = false;            // the route is driven: go to the final approach
    std::string failure;          // non-empty: end in FAILED with this reason
    std::size_t target = 0;       // index (in the targets) of the pose driven to now
    Pose2D desired;               // desired pose of this step
    Point2D b_point;              // point B (tracking), the robot position otherwise
    Point2D b_reference;          // y_d (tracking), the desired position otherwise
    Point2D b_reference_velocity;
    double b_error = 0.0;         // m, |y - y_d|
  };
  // A new plan: targets = planTargets(plan), never empty.
  virtual void startRoute(const Pose2D& pose, const std::vector<Pose2D>& targets) = 0;
  // One step along the route; dt is the clock advance.
  virtual RouteStep driveRoute(const Pose2D& pose, double dt) = 0;
  // A turn on the spot that removes heading_error = theta - target heading: omega = -turn_gain * error near
  // zero, farther out at most the speed from which the turn brakes to rest at zero error with
  // turn_acceleration (unlimited otherwise: the limiters cap it).
  Twist2D turnTowards(double heading_error) const;

 private:
  void enter(ControllerState state, const std::string& message);
  // The clock advance since the last step, at most max_time_gap (0 on the first step of a plan).
  double advanceClock(double t);
  // The three parts of a step: along the route (TRACKING), on the goal pose (FINAL_APPROACH), and the
  // limiter on the command. Each fills its part of `reference`.
  Twist2D track(const Pose2D& pose, double dt, ControlReference& reference);
  Twist2D approachGoal(const Pose2D& pose, const Twist2D& velocity, double dt, ControlReference& reference);
  // The final turn on the spot: the profile from the heading error where it starts, then turnTowards.
  Twist2D finalTurn(double dt);
  void limit(const Twist2D& raw, double dt, ControlOutput& out);

  std::string name_;
  PathControllerParams params_;
  ControllerState state_ = ControllerState::kIdle;
  std::string message_;
  bool zero_pending_ = false;
  bool state_changed_ = false;
  double final_elapsed_ = 0.0;
  double rest_elapsed_ = 0.0;   // s the robot has been still within tolerance
  double last_time_ = 0.0;
  bool have_time_ = false;
  std::size_t steps_ = 0;
  std::size_t limited_steps_ = 0;
  std::size_t waypoint_index_ = 0;
  std::size_t plan_offset_ = 0;
  std::vector<Point2D> route_;  // start and targets: the distance left for the progress test
  std::size_t progress_segment_ = 0;  // the segment of route_ the robot was last projected on
  ProgressMonitor progress_;
  Twist2D last_command_;        // the acceleration limiter's reference (zero after every stop)
  bool ramping_down_ = false;   // IDLE after an empty plan while driving: commands slow down to zero
  double lower_bound_time_ = 0.0;
  Pose2D goal_;
  double goal_position_error_ = 0.0;
  double goal_heading_error_ = 0.0;
  struct FinalTurn {
    bool started = false;
    double start_error = 0.0;  // rad, the heading error where the turn started
    double elapsed = 0.0;      // s along `profile`
    TrapezoidalProfile profile;  // of |start_error|
  } final_turn_;
};

// Share of the top turn rate on the spot that the final turn's profile cruises at: the rest is for feedback.
inline constexpr double kFinalTurnSpeedShare = 0.9;

}  // namespace tb3_fsr

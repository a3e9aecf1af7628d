#include "tb3_fsr/control/path_controller.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tb3_fsr/common/path.h"
#include "tb3_fsr/control/time_bound.h"

namespace tb3_fsr {

const char* toString(ControllerState s) {
  switch (s) {
    case ControllerState::kIdle: return "IDLE";
    case ControllerState::kTracking: return "TRACKING";
    case ControllerState::kFinalApproach: return "FINAL_APPROACH";
    case ControllerState::kGoalReached: return "GOAL_REACHED";
    case ControllerState::kFailed: return "FAILED";
  }
  return "UNKNOWN";
}

namespace {
bool positiveFinite(double x) { return std::isfinite(x) && x > 0.0; }
}  // namespace

std::string validate(const PathControllerParams& p) {
  if (std::string why = validate(p.final_gains); !why.empty()) return "final " + why;
  if (!positiveFinite(p.goal.position) || !positiveFinite(p.goal.heading))
    return "goal tolerances must be finite and > 0";
  if (!positiveFinite(p.turn_gain)) return "turn_gain must be finite and > 0";
  if (!positiveFinite(p.turn_tolerance)) return "turn_tolerance must be finite and > 0";
  if (!positiveFinite(p.turn_acceleration)) return "turn_acceleration must be finite and > 0";
  if (!positiveFinite(p.final_approach_timeout)) return "final_approach_timeout must be finite and > 0";
  if (!positiveFinite(p.max_time_gap)) return "max_time_gap must be finite and > 0";
  if (!positiveFinite(p.progress.timeout) || !positiveFinite(p.progress.distance) ||
      !positiveFinite(p.progress.heading))
    return "progress timeout, distance and heading must be finite and > 0";
  if (!positiveFinite(p.rest.linear) || !positiveFinite(p.rest.angular) || !(p.rest.duration >= 0.0))
    return "rest tolerances must be finite and > 0, rest duration >= 0";
  if (std::string why = validate(p.limits); !why.empty()) return why;
  if (std::string why = validate(p.accel); !why.empty()) return why;
  if (p.turn_acceleration > p.accel.max_angular) return "turn_acceleration exceeds the robot's max_angular_accel";
  return {};
}

PathController::PathController(std::string name, const PathControllerParams& params)
    : name_(std::move(name)), params_(params), progress_(params.progress) {}

Twist2D PathController::turnTowards(double heading_error) const {
  // Braking from omega at turn_acceleration a takes omega^2 / (2 a) of heading; the curve
  // omega^2 = 2 a |e| - (a / k)^2 joins omega = k |e| at |e| = a / k^2 with the same slope, and the
  // proportional part brakes at k^2 |e| <= a there.
  const double k = params_.turn_gain, a = params_.turn_acceleration, e = std::abs(heading_error);
  const double speed = e <= a / (k * k) ? k * e : std::sqrt(2.0 * a * e - a * a / (k * k));
  return {0.0, heading_error > 0.0 ? -speed : speed};
}

void PathController::enter(ControllerState state, const std::string& message) {
  if (state != state_) state_changed_ = true;
  state_ = state;
  message_ = message;
  if (!active()) zero_pending_ = true;
}

void PathController::fail(const std::string& reason) {
  ramping_down_ = false;  // a fault stops at once: one zero command
  enter(ControllerState::kFailed, reason);
}

void PathController::setPlan(const std::vector<Pose2D>& plan, const Pose2D& pose, double t) {
  steps_ = 0;
  limited_steps_ = 0;
  final_elapsed_ = 0.0;
  rest_elapsed_ = 0.0;
  last_time_ = t;
  have_time_ = std::isfinite(t);
  lower_bound_time_ = 0.0;
  waypoint_index_ = 0;
  if (plan.empty()) {
    // A stop while driving (a cancel) slows down within the acceleration limits; FAILED stops at once.
    ramping_down_ = last_command_.v != 0.0 || last_command_.omega != 0.0;
    enter(ControllerState::kIdle, ramping_down_ ? "empty plan: stopping" : "empty plan: stopped");
    return;
  }
  ramping_down_ = false;
  for (std::size_t i = 0; i < plan.size(); ++i) {
    if (!isFinite(plan[i])) {
      fail("plan pose " + std::to_string(i) + " is not finite");
      return;
    }
  }
  if (!isFinite(pose)) {
    fail("robot pose is not finite when the plan arrived");
    return;
  }
  const std::vector<Pose2D> targets = planTargets(plan);
  plan_offset_ = plan.size() - targets.size();
  goal_ = targets.back();
  lower_bound_time_ = tb3_fsr::lowerBoundTime(pose, targets, params_.limits);
  route_ = routeFrom(pose, targets);
  progress_segment_ = 0;
  progress_.start();
  goal_position_error_ = distance(pose, goal_);
  goal_heading_error_ = angleDiff(pose.theta, goal_.theta);
  startRoute(pose, targets);
  enter(ControllerState::kTracking, "driving a plan of " + std::to_string(plan.size()) + " poses");
  waypoint_index_ = plan_offset_;
}

ControlOutput PathController::step(const Pose2D& pose, const Twist2D& velocity, double t) {
  ControlOutput out;
  if (!active() && ramping_down_) {
    // One command per step towards zero within the acceleration limits; the zero is the last.
    const double dt = std::isfinite(t) ? advanceClock(t) : 0.0;
    out.command = std::isfinite(t) ? limitAcceleration({}, last_command_, dt, params_.accel).twist : Twist2D{};
    out.publish = true;
    last_command_ = out.command;
    ramping_down_ = out.command.v != 0.0 || out.command.omega != 0.0;
    zero_pending_ = ramping_down_;
  } else if (!active()) {
    out.publish = zero_pending_;
    zero_pending_ = false;
    if (out.publish) last_command_ = {};
  } else if (!isFinite(pose) || !isFinite(velocity) || !std::isfinite(t)) {
    // Nothing advances on a bad input; the robot is held still.
    out.pose_invalid = true;
    out.publish = true;
    last_command_ = {};
  } else {
    const double dt = advanceClock(t);
    ++steps_;
    out.stepped = true;
    goal_position_error_ = distance(pose, goal_);
    goal_heading_error_ = angleDiff(pose.theta, goal_.theta);

    ControlReference& ref = out.reference;
    ref.pose = pose;
    ref.b_point = position(pose);
    Twist2D raw;
    if (state_ == ControllerState::kTracking) raw = track(pose, dt, ref);
    // Also in the step that ends the route: where tracking already left the robot within tolerance the
    // posture law must not run, since at a tiny rho it turns towards the residual offset (gamma is its direction).
    if (state_ == ControllerState::kFinalApproach) raw = approachGoal(pose, velocity, dt, ref);
    ref.polar = polarError(pose, ref.desired);
    ref.position_error = distance(pose, ref.desired);
    ref.heading_error = angleDiff(pose.theta, ref.desired.theta);
    limit(raw, dt, out);
    out.publish = true;
  }
  out.state = state_;
  out.state_changed = state_changed_;
  state_changed_ = false;
  return out;
}

double PathController::advanceClock(double t) {
  const double dt = have_time_ ? std::clamp(t - last_time_, 0.0, params_.max_time_gap) : 0.0;
  last_time_ = t;
  have_time_ = true;
  return dt;
}

Twist2D PathController::track(const Pose2D& pose, double dt, ControlReference& ref) {
  const RouteStep r = driveRoute(pose, dt);
  waypoint_index_ = r.target + plan_offset_;
  if (r.done && r.failure.empty()) {
    enter(ControllerState::kFinalApproach, "final approach");
    final_elapsed_ = 0.0;
    rest_elapsed_ = 0.0;
    final_turn_ = {};
    return {};  // the reference stays the robot's own position until the final approach fills it
  }
  ref.desired = r.desired;
  ref.b_point = r.b_point;
  ref.b_reference = r.b_reference;
  ref.b_reference_velocity = r.b_reference_velocity;
  ref.b_error = r.b_error;
  if (!r.failure.empty()) {
    fail(r.failure);
    return {};
  }
  if (progress_.update(remainingLength(position(pose), route_, progress_segment_),
                       angleDiff(pose.theta, r.desired.theta), dt)) {
    char msg[120];
    std::snprintf(msg, sizeof msg, "no progress for %.1f s at (%.3f, %.3f)", progress_.stalled(), pose.x, pose.y);
    fail(msg);
    return {};
  }
  return r.command;
}

Twist2D PathController::approachGoal(const Pose2D& pose, const Twist2D& velocity, double dt,
                                     ControlReference& ref) {
  ref.desired = goal_;
  ref.b_reference = position(goal_);
  const bool within =
      goal_position_error_ <= params_.goal.position && std::abs(goal_heading_error_) <= params_.goal.heading;
  // At rest: the measured velocity stays within `rest` for rest.duration while the zero is commanded (a
  // reversal passes through zero for a step; a late measurement still shows the motion before the zero).
  const bool still = std::abs(velocity.v) <= params_.rest.linear && std::abs(velocity.omega) <= params_.rest.angular;
  rest_elapsed_ = within && still ? rest_elapsed_ + dt : 0.0;
  if (within && still && rest_elapsed_ >= params_.rest.duration - 1e-9) {
    char msg[160];
    std::snprintf(msg, sizeof msg, "goal reached at rest: position error %.4f m, heading error %.3f deg",
                  goal_position_error_, goal_heading_error_ * 180.0 / M_PI);
    enter(ControllerState::kGoalReached, msg);
    return {};
  }
  if (final_elapsed_ + dt > params_.final_approach_timeout) {
    char msg[200];
    std::snprintf(msg, sizeof msg,
                  "final approach timed out after %.1f s: position error %.4f m, heading error %.3f deg",
                  params_.final_approach_timeout, goal_position_error_, goal_heading_error_ * 180.0 / M_PI);
    fail(msg);
    return {};
  }
  final_elapsed_ += dt;
  // Inside the position tolerance the law's gamma is the direction of a sub-tolerance residual (at rho near
  // 1e-16 m, rounding noise): omega = k2 gamma would spin the robot towards it. The position is done there;
  // a turn on the spot (v = 0 keeps it) removes the heading error, down to turn_tolerance rather than to the
  // goal tolerance's edge, where the law leaves it (0.96 of 1 deg): a localized robot's heading by the truth
  // is that plus the estimate's error. Then the commanded zero: the goal is reached once the robot stopped.
  if (goal_position_error_ <= params_.goal.position) {
    if (std::abs(goal_heading_error_) <= std::min(params_.turn_tolerance, params_.goal.heading)) {
      final_turn_ = {};  // pushed out of tolerance again, the robot starts a new turn from where it is
      return {};
    }
    // The posture law's v = k1 rho cos(gamma) stays: the along-heading part of the position error, well
    // defined at any rho, so a drive that lags holds its place while the robot turns.
    Twist2D turn = finalTurn(dt);
    turn.v = postureRegulationLaw(polarError(pose, goal_), params_.final_gains).v;
    return turn;
  }
  final_turn_ = {};
  return postureRegulationLaw(polarError(pose, goal_), params_.final_gains);
}

Twist2D PathController::finalTurn(double dt) {
  FinalTurn& turn = final_turn_;
  if (!turn.started) {
    const double speed = kFinalTurnSpeedShare * maxTurnRateOnTheSpot(params_.limits);
    turn = {true, goal_heading_error_, 0.0,
            TrapezoidalProfile(std::abs(goal_heading_error_), speed, params_.turn_acceleration)};
  } else {
    turn.elapsed += dt;
  }
  if (turn.elapsed >= turn.profile.duration()) return turnTowards(goal_heading_error_);
  // The profile's heading error falls from start_error to 0; omega is its rate plus feedback on the gap.
  const double sign = turn.start_error > 0.0 ? 1.0 : -1.0;
  const double reference = sign * (turn.profile.distance() - turn.profile.position(turn.elapsed));
  const double feedforward = -sign * turn.profile.speed(turn.elapsed);
  return {0.0, feedforward - params_.turn_gain * angleDiff(goal_heading_error_, reference)};
}

void PathController::limit(const Twist2D& raw, double dt, ControlOutput& out) {
  if (!active()) {
    zero_pending_ = false;  // this step's zero command is the one
    last_command_ = {};
    return;
  }
  // Every command goes through both limiters (a non-finite one becomes zero); the first step of a plan
  // (dt = 0) keeps the last command.
  const LimitedTwist velocity = limitTwist(raw, params_.limits);
  const LimitedTwist accel = limitAcceleration(velocity.twist, last_command_, dt, params_.accel);
  out.command = accel.twist;
  out.limited = velocity.limited || accel.limited;
  if (out.limited) ++limited_steps_;
  last_command_ = out.command;
}

}  // namespace tb3_fsr

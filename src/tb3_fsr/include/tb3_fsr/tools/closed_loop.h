// Closed-loop runs of a controller with the unicycle model (exact arcs, seed eq. 2.2), no ROS: the harness of
// the controller tests and of bench_controllers. The drive reaches each command through the robot's
// acceleration limits (tb3_fsr::limitAcceleration, as the simulator does). Measures what the benchmark reports.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "tb3_fsr/control/path_controller.h"

namespace tb3_fsr {

struct ClosedLoopResult {
  ControllerState state = ControllerState::kIdle;  // at the end of the run
  std::string message;
  double time = 0.0;                 // s until GOAL_REACHED / FAILED (or the time limit)
  double lower_bound_time = 0.0;     // s, lowerBoundTime of the plan from the start pose
  Pose2D final_pose;                 // where the robot comes to rest after the end (its drive's dynamics)
  double final_position_error = 0.0; // m, of final_pose
  double final_heading_error = 0.0;  // rad
  double max_cross_track = 0.0;      // m, wheel-axle centre to the route (start + plan targets)
  int velocity_sign_changes = 0;     // of v, from above +5 mm/s to below -5 mm/s or back
  int stops = 0;                     // of the robot while TRACKING (stop_counter.h)
  std::size_t steps = 0;
  std::size_t limited_steps = 0;
  bool limits_held = true;           // every command within the limits and finite
  bool accel_held = true;            // every published command within the acceleration limits of the last
  double max_linear_accel_cmd = 0.0; // m/s^2, largest |dv| / dt between published commands
  double max_angular_accel_cmd = 0.0;// rad/s^2
  bool stop_command_sent = false;    // the step that ended the plan published a zero command
  bool silent_after_end = false;     // and the step after it published nothing
};

struct ClosedLoopStep {
  double time;
  Pose2D pose;          // before the command is applied
  Twist2D velocity;     // the robot's, before the command is applied
  const ControlOutput& output;
};

// What the robot does with a command (default: exactly that) before its acceleration limits; a test can model
// a miscalibrated drive.
using Actuator = std::function<Twist2D(const Twist2D&)>;

// Runs `controller` on `plan` from `start` (at rest) at period dt until a terminal state (plus one more step,
// to see the silence) or max_time; `observer` sees every step; `accel` are the robot's acceleration limits.
ClosedLoopResult runClosedLoop(PathController& controller, const std::vector<Pose2D>& plan, const Pose2D& start,
                               double dt, double max_time,
                               const std::function<void(const ClosedLoopStep&)>& observer = {},
                               const Actuator& actuator = {}, const AccelerationLimits& accel = {});

}  // namespace tb3_fsr

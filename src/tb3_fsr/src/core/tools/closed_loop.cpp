#include "tb3_fsr/tools/closed_loop.h"

#include <algorithm>
#include <cmath>

#include "tb3_fsr/common/path.h"
#include "tb3_fsr/tools/stop_counter.h"

namespace tb3_fsr {

namespace {
// Reversals smaller than this are tracking noise, not manoeuvres.
constexpr double kSignDeadBand = 0.005;  // m/s
// A robot this slow (m/s, rad/s) has come to rest.
constexpr double kRest = 1e-9;
}  // namespace

ClosedLoopResult runClosedLoop(PathController& controller, const std::vector<Pose2D>& plan, const Pose2D& start,
                               double dt, double max_time,
                               const std::function<void(const ClosedLoopStep&)>& observer,
                               const Actuator& actuator, const AccelerationLimits& accel) {
  ClosedLoopResult r;
  const std::vector<Point2D> route = routeFrom(start, planTargets(plan));
  Pose2D pose = start;
  Twist2D velocity;       // the robot's
  Twist2D last_command;   // the last published command (the robot starts at rest)
  controller.setPlan(plan, pose, 0.0);
  r.lower_bound_time = controller.lowerBoundTime();
  const long max_steps = static_cast<long>(std::ceil(max_time / dt));
  int last_sign = 0;
  bool ended = false;
  StopCounter stops;
  // One step of the robot: it holds the last published command (a silent step changes nothing) and reaches
  // it through its acceleration limits.
  const auto move = [&] {
    const Twist2D commanded = actuator ? actuator(last_command) : last_command;
    velocity = limitAcceleration(commanded, velocity, dt, accel).twist;
    pose = integrateArc(pose, velocity, dt);
  };
  for (long k = 0; k <= max_steps; ++k) {
    const double t = k * dt;
    const ControlOutput out = controller.step(pose, velocity, t);
    if (observer) observer({t, pose, velocity, out});
    stops.update(t, velocity.v, out.state == ControllerState::kTracking);
    if (out.publish) {
      if (!withinLimits(out.command)) r.limits_held = false;
      if (!withinAcceleration(last_command, out.command, dt, controller.params().accel)) r.accel_held = false;
      r.max_linear_accel_cmd = std::max(r.max_linear_accel_cmd, std::abs(out.command.v - last_command.v) / dt);
      r.max_angular_accel_cmd =
          std::max(r.max_angular_accel_cmd, std::abs(out.command.omega - last_command.omega) / dt);
      last_command = out.command;
    }
    if (ended) {
      r.silent_after_end = !out.publish;
      break;
    }
    r.max_cross_track = std::max(r.max_cross_track, distanceToPolyline(position(pose), route));
    const double v = out.command.v;
    const int sign = v > kSignDeadBand ? 1 : (v < -kSignDeadBand ? -1 : 0);
    if (sign != 0 && last_sign != 0 && sign != last_sign) ++r.velocity_sign_changes;
    if (sign != 0) last_sign = sign;
    r.time = t;
    if (!controller.active()) {
      ended = true;
      r.stop_command_sent = out.publish && out.command.v == 0.0 && out.command.omega == 0.0;
    }
    move();
  }
  // After the end the robot stops where its drive takes it: the final pose is where it comes to rest.
  for (long k = 0; ended && k < max_steps && (std::abs(velocity.v) > kRest || std::abs(velocity.omega) > kRest); ++k)
    move();
  r.stops = stops.finish(r.time);
  r.state = controller.state();
  r.message = controller.message();
  r.final_pose = pose;
  r.final_position_error = distance(pose, controller.goal());
  r.final_heading_error = angleDiff(pose.theta, controller.goal().theta);
  r.steps = controller.steps();
  r.limited_steps = controller.limitedSteps();
  return r;
}

}  // namespace tb3_fsr

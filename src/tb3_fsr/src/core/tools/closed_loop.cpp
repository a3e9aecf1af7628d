#include "tb3_fsr/tools/closed_loop.h"

#include <algorithm>
#include <cmath>

#include "tb3_fsr/common/path.h"

namespace tb3_fsr {

namespace {
// Reversals smaller than this are tracking noise, not manoeuvres.
constexpr double kSignDeadBand = 0.005;  // m/s
}  // namespace

ClosedLoopResult runClosedLoop(PathController& controller, const std::vector<Pose2D>& plan, const Pose2D& start,
                               double dt, double max_time,
                               const std::function<void(const ClosedLoopStep&)>& observer,
                               const Actuator& actuator) {
  ClosedLoopResult r;
  const std::vector<Point2D> route = routeFrom(start, planTargets(plan));
  Pose2D pose = start;
  controller.setPlan(plan, pose, 0.0);
  r.lower_bound_time = controller.lowerBoundTime();
  const long max_steps = static_cast<long>(std::ceil(max_time / dt));
  int last_sign = 0;
  bool ended = false;
  for (long k = 0; k <= max_steps; ++k) {
    const double t = k * dt;
    const ControlOutput out = controller.step(pose, t);
    if (observer) observer({t, pose, out});
    if (out.publish && !withinLimits(out.command)) r.limits_held = false;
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
      continue;
    }
    pose = integrateArc(pose, actuator ? actuator(out.command) : out.command, dt);
  }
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

#include "tb3_fsr/control/controller_params.h"

#include <cmath>


namespace tb3_fsr {

PostureGains loadPostureGains(const ParamSource& src, const std::string& ns, const PostureGains& d) {
  return {positiveParam(src, ns + "/k1", d.k1), positiveParam(src, ns + "/k2", d.k2),
          positiveParam(src, ns + "/k3", d.k3)};
}

PathControllerParams loadPathControllerParams(const ParamSource& src) {
  PathControllerParams p;
  p.final_gains = loadPostureGains(src, "final_gains", p.final_gains);
  p.goal.position = positiveParam(src, "goal_tolerance/position", p.goal.position);
  p.goal.heading = positiveParam(src, "goal_tolerance/heading_deg", p.goal.heading * 180.0 / M_PI) * M_PI / 180.0;
  p.turn_gain = positiveParam(src, "turn_gain", p.turn_gain);
  p.turn_tolerance = positiveParam(src, "turn_tolerance_deg", p.turn_tolerance * 180.0 / M_PI) * M_PI / 180.0;
  p.turn_acceleration = positiveParam(src, "turn_acceleration", p.turn_acceleration);
  p.final_approach_timeout = positiveParam(src, "final_approach_timeout", p.final_approach_timeout);
  p.max_time_gap = positiveParam(src, "max_time_gap", p.max_time_gap);
  p.progress.timeout = positiveParam(src, "progress/timeout", p.progress.timeout);
  p.progress.distance = positiveParam(src, "progress/distance", p.progress.distance);
  p.progress.heading = positiveParam(src, "progress/heading_deg", p.progress.heading * 180.0 / M_PI) * M_PI / 180.0;
  p.rest.linear = positiveParam(src, "rest/linear", p.rest.linear);
  p.rest.angular = positiveParam(src, "rest/angular", p.rest.angular);
  p.rest.duration = nonNegativeParam(src, "rest/duration", p.rest.duration);
  p.limits = loadVelocityLimits(src, "robot");
  p.accel = loadAccelerationLimits(src, "robot");
  requireValid(src, validate(p));
  return p;
}

WaypointParams loadWaypointParams(const ParamSource& src) {
  WaypointParams p;
  p.gains = loadPostureGains(src, "gains", p.gains);
  p.switch_tolerance = positiveParam(src, "switch_tolerance", p.switch_tolerance);
  p.turn_first = boolParam(src, "turn_first", p.turn_first);
  requireValid(src, validate(p));
  return p;
}

TrackingParams loadTrackingParams(const ParamSource& src, const VelocityLimits& limits,
                                  const AccelerationLimits& accel) {
  TrackingParams p;
  p.gains.k1 = positiveParam(src, "gains/k1", p.gains.k1);
  p.gains.k2 = positiveParam(src, "gains/k2", p.gains.k2);
  p.gains.b = positiveParam(src, "gains/b", p.gains.b);
  const std::string reference = stringParam(src, "reference", toString(p.reference));
  if (!parseReferenceKind(reference, p.reference))
    throw ParamError(src.resolve("reference") + " must be continuous or polyline (got '" + reference + "')");
  p.polyline_speed = positiveParam(src, "polyline_speed", p.polyline_speed);
  TrajectoryLimits& t = p.trajectory;
  t.max_speed = positiveParam(src, "trajectory/max_speed", t.max_speed);
  t.max_wheel_rim = positiveParam(src, "trajectory/max_wheel_rim", t.max_wheel_rim);
  t.max_acceleration = positiveParam(src, "trajectory/max_acceleration", t.max_acceleration);
  t.max_turn_rate = positiveParam(src, "trajectory/max_turn_rate", t.max_turn_rate);
  t.max_turn_acceleration = positiveParam(src, "trajectory/max_turn_acceleration", t.max_turn_acceleration);
  BlendParams& b = p.blend;
  b.max_deviation = positiveParam(src, "blend/max_deviation", b.max_deviation);
  b.min_blend = positiveParam(src, "blend/min_blend", b.min_blend);
  b.max_turn = positiveParam(src, "blend/max_turn_deg", b.max_turn * 180.0 / M_PI) * M_PI / 180.0;
  b.check_spacing = positiveParam(src, "blend/check_spacing", b.check_spacing);
  b.shrink = positiveParam(src, "blend/shrink", b.shrink);
  p.switch_distance = positiveParam(src, "switch_distance", p.switch_distance);
  p.switch_radius = nonNegativeParam(src, "switch_radius", p.switch_radius);
  p.settle_timeout = positiveParam(src, "settle_timeout", p.settle_timeout);
  requireValid(src, validate(p, limits, accel));
  return p;
}

}  // namespace tb3_fsr

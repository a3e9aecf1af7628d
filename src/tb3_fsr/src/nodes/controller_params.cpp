#include "controller_params.h"

#include <cmath>

#include "tb3_fsr/ros/params.h"

namespace tb3_fsr {

PostureGains loadPostureGains(const ros::NodeHandle& pnh, const std::string& ns, const PostureGains& d) {
  return {positiveParam(pnh, ns + "/k1", d.k1), positiveParam(pnh, ns + "/k2", d.k2),
          positiveParam(pnh, ns + "/k3", d.k3)};
}

PathControllerParams loadPathControllerParams(const ros::NodeHandle& pnh) {
  PathControllerParams p;
  p.final_gains = loadPostureGains(pnh, "final_gains", p.final_gains);
  p.goal.position = positiveParam(pnh, "goal_tolerance/position", p.goal.position);
  p.goal.heading = positiveParam(pnh, "goal_tolerance/heading_deg", p.goal.heading * 180.0 / M_PI) * M_PI / 180.0;
  p.turn_gain = positiveParam(pnh, "turn_gain", p.turn_gain);
  p.turn_tolerance = positiveParam(pnh, "turn_tolerance_deg", p.turn_tolerance * 180.0 / M_PI) * M_PI / 180.0;
  p.turn_acceleration = positiveParam(pnh, "turn_acceleration", p.turn_acceleration);
  p.final_approach_timeout = positiveParam(pnh, "final_approach_timeout", p.final_approach_timeout);
  p.max_time_gap = positiveParam(pnh, "max_time_gap", p.max_time_gap);
  p.progress.timeout = positiveParam(pnh, "progress/timeout", p.progress.timeout);
  p.progress.distance = positiveParam(pnh, "progress/distance", p.progress.distance);
  p.progress.heading = positiveParam(pnh, "progress/heading_deg", p.progress.heading * 180.0 / M_PI) * M_PI / 180.0;
  p.rest.linear = positiveParam(pnh, "rest/linear", p.rest.linear);
  p.rest.angular = positiveParam(pnh, "rest/angular", p.rest.angular);
  p.rest.duration = nonNegativeParam(pnh, "rest/duration", p.rest.duration);
  p.limits = loadVelocityLimits(pnh, "robot");
  p.accel = loadAccelerationLimits(pnh, "robot");
  requireValid(pnh, validate(p));
  return p;
}

WaypointParams loadWaypointParams(const ros::NodeHandle& pnh) {
  WaypointParams p;
  p.gains = loadPostureGains(pnh, "gains", p.gains);
  p.switch_tolerance = positiveParam(pnh, "switch_tolerance", p.switch_tolerance);
  p.turn_first = boolParam(pnh, "turn_first", p.turn_first);
  requireValid(pnh, validate(p));
  return p;
}

TrackingParams loadTrackingParams(const ros::NodeHandle& pnh, const VelocityLimits& limits,
                                  const AccelerationLimits& accel) {
  TrackingParams p;
  p.gains.k1 = positiveParam(pnh, "gains/k1", p.gains.k1);
  p.gains.k2 = positiveParam(pnh, "gains/k2", p.gains.k2);
  p.gains.b = positiveParam(pnh, "gains/b", p.gains.b);
  const std::string reference = stringParam(pnh, "reference", toString(p.reference));
  if (!parseReferenceKind(reference, p.reference))
    throw ParamError(pnh.resolveName("reference") + " must be continuous or polyline (got '" + reference + "')");
  p.polyline_speed = positiveParam(pnh, "polyline_speed", p.polyline_speed);
  TrajectoryLimits& t = p.trajectory;
  t.max_speed = positiveParam(pnh, "trajectory/max_speed", t.max_speed);
  t.max_wheel_rim = positiveParam(pnh, "trajectory/max_wheel_rim", t.max_wheel_rim);
  t.max_acceleration = positiveParam(pnh, "trajectory/max_acceleration", t.max_acceleration);
  t.max_turn_rate = positiveParam(pnh, "trajectory/max_turn_rate", t.max_turn_rate);
  t.max_turn_acceleration = positiveParam(pnh, "trajectory/max_turn_acceleration", t.max_turn_acceleration);
  BlendParams& b = p.blend;
  b.max_deviation = positiveParam(pnh, "blend/max_deviation", b.max_deviation);
  b.min_blend = positiveParam(pnh, "blend/min_blend", b.min_blend);
  b.max_turn = positiveParam(pnh, "blend/max_turn_deg", b.max_turn * 180.0 / M_PI) * M_PI / 180.0;
  b.check_spacing = positiveParam(pnh, "blend/check_spacing", b.check_spacing);
  b.shrink = positiveParam(pnh, "blend/shrink", b.shrink);
  p.switch_distance = positiveParam(pnh, "switch_distance", p.switch_distance);
  p.switch_radius = nonNegativeParam(pnh, "switch_radius", p.switch_radius);
  p.settle_timeout = positiveParam(pnh, "settle_timeout", p.settle_timeout);
  requireValid(pnh, validate(p, limits, accel));
  return p;
}

}  // namespace tb3_fsr

#include "tb3_fsr/control/time_bound.h"

#include <cmath>

#include "tb3_fsr/common/path.h"
#include "tb3_fsr/control/trapezoidal_profile.h"

namespace tb3_fsr {

namespace {

// What a route asks of the robot: its length and its turns (rad): at the start, at the vertices, at the goal.
struct RouteDemand {
  double length = 0.0;
  double start_turn = 0.0;
  double vertex_turns = 0.0;
  double goal_turn = 0.0;
};

RouteDemand routeDemand(const Pose2D& start, const std::vector<Pose2D>& targets) {
  RouteDemand d;
  Point2D at = position(start);
  double heading = start.theta;
  bool first = true;
  for (const Pose2D& t : targets) {
    const Point2D to = position(t);
    const double segment = distance(at, to);
    if (segment < kMinSegmentLength) continue;
    const double direction = std::atan2(to.y - at.y, to.x - at.x);
    (first ? d.start_turn : d.vertex_turns) += std::abs(angleDiff(direction, heading));
    first = false;
    d.length += segment;
    at = to;
    heading = direction;
  }
  if (!targets.empty()) d.goal_turn = std::abs(angleDiff(targets.back().theta, heading));
  return d;
}

}  // namespace

double lowerBoundTime(const Pose2D& start, const std::vector<Pose2D>& targets, const VelocityLimits& limits) {
  const RouteDemand d = routeDemand(start, targets);
  return d.length / limits.max_linear + (d.start_turn + d.vertex_turns + d.goal_turn) / limits.max_angular;
}

double lowerBoundTimeWithAcceleration(const Pose2D& start, const std::vector<Pose2D>& targets,
                                      const VelocityLimits& limits, const AccelerationLimits& accel) {
  const RouteDemand d = routeDemand(start, targets);
  const double top = maxTurnRateOnTheSpot(limits);
  auto turn = [&](double angle) { return TrapezoidalProfile(angle, top, accel.max_angular).duration(); };
  return TrapezoidalProfile(d.length, limits.max_linear, accel.max_linear).duration() + turn(d.start_turn) +
         d.vertex_turns / limits.max_angular + turn(d.goal_turn);
}

}  // namespace tb3_fsr

// Lower bound of the time to goal for a plan, for benchmarks and the demo's metrics: the route length at the
// top speed plus every turn on the spot at the top turn rate: from the start yaw to the first segment, at every
// vertex, and from the last segment to the goal yaw. Why a bound: the wheel limit |v| + (d/2)|omega| <= 0.2272
// makes driving and turning share one budget, |v| / 0.2272 + |omega| / 2.84 <= 1, so a robot that drives the
// route and makes its turns needs at least length / 0.2272 + turns / 2.84; the 0.22 m/s cap on v brings the
// first term to length / 0.22 except for the little time spent turning at speed.
#pragma once

#include <vector>

#include "tb3_fsr/common/limits.h"
#include "tb3_fsr/common/pose.h"

namespace tb3_fsr {

// `start`: the robot's pose when the plan arrived; `targets`: planTargets(plan).
double lowerBoundTime(const Pose2D& start, const std::vector<Pose2D>& targets, const VelocityLimits& limits = {});

// The same bound with the acceleration limits too (bench_controllers' accel_bound_s): the turn at the start
// begins at rest and the one at the goal ends at rest, so each takes at least a rest-to-rest profile at
// (maxTurnRateOnTheSpot, accel.max_angular); the drive starts and ends at rest, a rest-to-rest profile over the
// length at (limits.max_linear, accel.max_linear); the vertex turns count as above. On a short route the
// accelerations are most of it: 0.5 m with turns of 37 and 157 deg needs 5.1 s, where lowerBoundTime says 3.5 s.
double lowerBoundTimeWithAcceleration(const Pose2D& start, const std::vector<Pose2D>& targets,
                                      const VelocityLimits& limits = {}, const AccelerationLimits& accel = {});

}  // namespace tb3_fsr

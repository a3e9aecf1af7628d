// The reference of the tracking controller: y_d(t) and y_d_dot(t) of point B (seed section 3.2), from the
// robot's start pose through the plan's targets. Two kinds:
//   ContinuousTrajectory (continuous_trajectory.h): the project's; B is b ahead of an axle that drives a
//     continuous path through the vertices (corners blended by clothoids) without stopping, within the
//     velocity and acceleration limits below;
//   PolylineTrajectory (polyline_trajectory.h): the seed's code; y_d runs along the vertices' polyline at a
//     constant speed.
#pragma once

#include <cstddef>
#include <string>

#include "tb3_fsr/common/pose.h"

namespace tb3_fsr {

// What the continuous reference may use of the Burger's limits (0.22 m/s, wheel rim 0.2272 m/s, 2.84 rad/s,
// 2.5 m/s^2, 3.2 rad/s^2): the rest is room for the feedback term.
struct TrajectoryLimits {
  double max_speed = 0.215;             // m/s of the axle
  double max_wheel_rim = 0.22;          // m/s, |v| + (d/2)|omega| of the axle's motion
  double max_acceleration = 1.0;        // m/s^2 along the path
  double max_turn_rate = 2.5;           // rad/s
  double max_turn_acceleration = 3.0;   // rad/s^2, |domega/dt| = |a kappa + v^2 dkappa/ds|
};

// Empty when valid, else what is wrong.
std::string validate(const TrajectoryLimits& limits);

struct TrajectorySample {
  Point2D position;   // y_d
  Point2D velocity;   // y_d_dot, m/s
  Pose2D axle;        // the desired pose of the robot (for the continuous reference: B at y_d)
};

class OutputTrajectory {
 public:
  virtual ~OutputTrajectory() = default;
  virtual double duration() const = 0;
  // At t >= duration() the end, at rest.
  virtual TrajectorySample sample(double t) const = 0;
  // Index (in the plan's targets) of the target the reference is heading for at time t.
  virtual std::size_t targetAt(double t) const = 0;
};

}  // namespace tb3_fsr

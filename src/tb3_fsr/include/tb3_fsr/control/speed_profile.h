// The time law along one section of the continuous reference: the fastest speed profile from rest to rest
// within TrajectoryLimits, by the classic forward-backward pass over a grid in arc length (at most 1 cm):
//   v <= max_speed,  v (1 + (d/2)|kappa|) <= max_wheel_rim,  v |kappa| <= max_turn_rate,
//   v^2 |dkappa/ds| <= max_turn_acceleration                                     (speeds at each point)
//   |dv/dt| <= max_acceleration,  |domega/dt| = |a kappa + v^2 dkappa/ds| <= max_turn_acceleration
//                                                                                 (between points)
// omega = v kappa of an axle on the path. The acceleration bound uses the sign of dkappa/ds: speeding up out of
// a curve (|kappa| falling) may use more than speeding up into one. Constant acceleration between grid points.
#pragma once

#include <vector>

#include "tb3_fsr/control/clothoid_path.h"
#include "tb3_fsr/control/trajectory.h"

namespace tb3_fsr {

class SpeedProfile {
 public:
  SpeedProfile(const ClothoidPath& path, const TrajectoryLimits& limits, double half_wheel_separation);

  double duration() const { return t_.empty() ? 0.0 : t_.back(); }
  struct State {
    double s = 0.0;  // m along the path
    double v = 0.0;  // m/s
  };
  // Clamped to [0, duration].
  State at(double t) const;

 private:
  std::vector<double> s_, v_, t_;
};

}  // namespace tb3_fsr

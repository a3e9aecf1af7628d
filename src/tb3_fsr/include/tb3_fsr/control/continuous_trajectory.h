// The project's reference for point B: the axle drives a continuous path through the plan's vertices
// (blended_route.h: lines and clothoid-pair corners inside the costmap's free cells) with the fastest speed
// profile within TrajectoryLimits (speed_profile.h), and B = axle + b (cos, sin)(heading) runs b ahead of it:
//   y_d = p(s) + b t(s),   y_d_dot = v (t + b kappa n)        (t, n: the path's unit tangent and normal)
// so tracking y_d exactly is v = ds/dt, omega = v kappa: the robot never stops at a vertex. It turns on the spot
// only where it must: from the start yaw onto the first segment, and at a cusp (a corner without a blend).
// The reference ends at rest on the goal position heading along the last segment; the final approach
// (PathController) then turns to the goal yaw, as the seed switches to posture regulation at the end.
#pragma once

#include <vector>

#include "tb3_fsr/control/blended_route.h"
#include "tb3_fsr/control/speed_profile.h"
#include "tb3_fsr/control/trajectory.h"
#include "tb3_fsr/control/trapezoidal_profile.h"

namespace tb3_fsr {

class ContinuousTrajectory : public OutputTrajectory {
 public:
  // `targets`: the plan without its start pose; b > 0; `check`: the clearance test of the blends (may be empty).
  ContinuousTrajectory(const Pose2D& start, const std::vector<Pose2D>& targets, double b,
                       const TrajectoryLimits& limits, double half_wheel_separation, const BlendParams& blend,
                       const SegmentCheck& check = {});

  double duration() const override { return duration_; }
  TrajectorySample sample(double t) const override;
  std::size_t targetAt(double t) const override;
  const BlendedRoute& route() const { return route_; }
  // Turns on the spot (at the start and at cusps) and sections driven.
  std::size_t pieceCount() const { return pieces_.size(); }

 private:
  struct Piece {
    double start_time = 0.0;
    double duration = 0.0;
    int section = -1;        // index in route_.sections, or -1 for a turn on the spot
    Point2D centre;          // turn: where the axle stands
    double heading = 0.0;    // turn: start heading
    double sign = 1.0;       // turn: direction
    TrapezoidalProfile turn;
    std::size_t target = 0;  // turn: the target of the section that follows
  };
  void addTurn(const Point2D& at, double from, double to, std::size_t target, const TrajectoryLimits& limits);
  TrajectorySample sampleAt(const Piece& piece, double tau) const;
  const Piece& pieceAt(double t) const;

  double b_;
  Pose2D start_;
  BlendedRoute route_;
  std::vector<SpeedProfile> profiles_;  // one per section
  std::vector<Piece> pieces_;
  double duration_ = 0.0;
};

}  // namespace tb3_fsr

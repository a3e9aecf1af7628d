// The seed's reference for point B, as its code (FSR_PROJ mapper/src/navigate.cpp) builds it: y_d runs along
// the polyline of the plan's vertices, from the start position to the goal, at one constant speed, and stays
// on the goal after; y_d_dot jumps at the start and at every vertex (the limiters smooth the commands). The
// desired pose is y_d itself, heading along its segment: the seed measures the Cartesian error |p - y_d|
// against it (fig. 4.7: the offset b, removed by the final posture regulation).
#pragma once

#include <vector>

#include "tb3_fsr/control/trajectory.h"

namespace tb3_fsr {

class PolylineTrajectory : public OutputTrajectory {
 public:
  // speed > 0, m/s of y_d.
  PolylineTrajectory(const Pose2D& start, const std::vector<Pose2D>& targets, double speed);

  double duration() const override { return duration_; }
  TrajectorySample sample(double t) const override;
  std::size_t targetAt(double t) const override;

 private:
  struct Segment {
    Point2D from;
    double heading = 0.0;
    double length = 0.0;
    double start_time = 0.0;
    std::size_t target = 0;
  };
  const Segment& segmentAt(double t) const;

  Pose2D start_;
  double speed_;
  std::vector<Segment> segments_;
  double duration_ = 0.0;
};

}  // namespace tb3_fsr

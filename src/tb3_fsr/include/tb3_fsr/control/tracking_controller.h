// Input/output feedback linearization tracking of a trajectory of point B (seed section 3.2) along the plan
// (trajectory.h explains the time law), then posture regulation on the goal pose (PathController): the
// tracking law controls B, not the heading, and leaves the axle b behind B; the switch removes that offset
// (seed figure 4.7). The switch happens when the trajectory is over and B is within switch_distance of its end.
#pragma once

#include <memory>
#include <vector>

#include "tb3_fsr/control/io_linearization.h"
#include "tb3_fsr/control/path_controller.h"
#include "tb3_fsr/control/trajectory.h"

namespace tb3_fsr {

struct TrackingParams {
  IoLinearizationGains gains;
  TrajectoryLimits trajectory;
  double switch_distance = 0.01;  // m, |y - y_d| at the end of the trajectory before the switch
  double settle_timeout = 10.0;   // s after the trajectory's end for B to get there, else FAILED
};

// Also checks that the trajectory keeps omega within the limits: B runs at most max(max_speed,
// b max_turn_rate), and |omega| <= |u| / b.
std::string validate(const TrackingParams& params, const VelocityLimits& limits);

class IoLinearizationController : public PathController {
 public:
  IoLinearizationController(const PathControllerParams& common, const TrackingParams& params);

  // The trajectory of the current plan (null before the first plan).
  const OutputTrajectory* trajectory() const { return trajectory_.get(); }

 protected:
  void startRoute(const Pose2D& pose, const std::vector<Pose2D>& targets) override;
  RouteStep driveRoute(const Pose2D& pose, double dt) override;

 private:
  TrackingParams params_;
  std::unique_ptr<OutputTrajectory> trajectory_;
  double time_ = 0.0;
};

}  // namespace tb3_fsr

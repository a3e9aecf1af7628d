// Input/output feedback linearization tracking of a reference of point B (seed section 3.2) along the plan
// (trajectory.h: the continuous reference or the seed's polyline), then posture regulation on the goal pose
// (PathController): the tracking law controls B, not the heading, and leaves the axle b behind B; the switch
// removes that offset (seed figure 4.7). The switch happens when the reference is over and B is within
// switch_distance of its end, or (switch_radius > 0, the seed's rule) once the axle is within switch_radius
// of the goal.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "tb3_fsr/control/blended_route.h"
#include "tb3_fsr/control/io_linearization.h"
#include "tb3_fsr/control/path_controller.h"
#include "tb3_fsr/control/trajectory.h"

namespace tb3_fsr {

enum class ReferenceKind { kContinuous, kPolyline };
// "continuous" | "polyline"; false for anything else.
bool parseReferenceKind(const std::string& name, ReferenceKind& kind);
const char* toString(ReferenceKind kind);

struct TrackingParams {
  IoLinearizationGains gains;
  ReferenceKind reference = ReferenceKind::kContinuous;
  TrajectoryLimits trajectory;    // the continuous reference
  BlendParams blend;              // its corners
  double polyline_speed = 0.15;   // m/s of y_d along the polyline reference
  double switch_distance = 0.01;  // m, |y - y_d| at the end of the reference before the switch
  double switch_radius = 0.0;     // m; > 0: also switch once the axle is this close to the goal
  double settle_timeout = 10.0;   // s after the reference's end for B to get there, else FAILED
};

// Also checks that the continuous reference is drivable within the robot's limits (it plans within the
// limiters, which then only trim the feedback), and that the polyline speed is.
std::string validate(const TrackingParams& params, const VelocityLimits& limits,
                     const AccelerationLimits& accel = {});

class IoLinearizationController : public PathController {
 public:
  IoLinearizationController(const PathControllerParams& common, const TrackingParams& params);

  // The clearance test of the continuous reference's corners for the plans that follow (empty: none).
  void setClearanceCheck(SegmentCheck check) { check_ = std::move(check); }
  // The reference of the current plan (null before the first plan).
  const OutputTrajectory* trajectory() const { return trajectory_.get(); }
  const TrackingParams& trackingParams() const { return params_; }

 protected:
  void startRoute(const Pose2D& pose, const std::vector<Pose2D>& targets) override;
  RouteStep driveRoute(const Pose2D& pose, double dt) override;

 private:
  TrackingParams params_;
  SegmentCheck check_;
  std::unique_ptr<OutputTrajectory> trajectory_;
  double time_ = 0.0;
};

}  // namespace tb3_fsr

#include "tb3_fsr/control/waypoint_controller.h"

#include <cmath>

#include "tb3_fsr/common/path.h"

namespace tb3_fsr {

std::string validate(const WaypointParams& p) {
  if (std::string why = validate(p.gains); !why.empty()) return why;
  if (!std::isfinite(p.switch_tolerance) || p.switch_tolerance <= 0.0) return "switch_tolerance must be > 0";
  return {};
}

WaypointPostureController::WaypointPostureController(const PathControllerParams& common,
                                                     const WaypointParams& params)
    : PathController("posture", common), params_(params) {}

void WaypointPostureController::startRoute(const Pose2D& pose, const std::vector<Pose2D>& targets) {
  // Each leg ends on a vertex heading along the segment that arrives at it (recomputed from the vertices,
  // which is what /plan carries; the goal yaw is the final approach's business).
  legs_.clear();
  Point2D at = position(pose);
  double heading = pose.theta;
  for (const Pose2D& t : targets) {
    const Point2D to = position(t);
    if (distance(at, to) >= kMinSegmentLength) heading = std::atan2(to.y - at.y, to.x - at.x);
    legs_.push_back({to.x, to.y, heading});
    at = to;
  }
  leg_ = 0;
  turning_ = params_.turn_first;
}

PathController::RouteStep WaypointPostureController::driveRoute(const Pose2D& pose, double) {
  RouteStep step;
  // Skip the legs already done (a vertex within the switching tolerance).
  while (leg_ < legs_.size() && distance(pose, legs_[leg_]) < params_.switch_tolerance) {
    ++leg_;
    turning_ = params_.turn_first;
  }
  if (leg_ == legs_.size()) {
    step.done = true;
    step.target = legs_.size() - 1;
    return step;
  }
  const Pose2D& target = legs_[leg_];
  step.target = leg_;
  step.desired = target;
  step.b_point = position(pose);
  step.b_reference = position(target);
  const PolarError e = polarError(pose, target);
  step.b_error = e.rho;
  if (turning_) {
    const double bearing = std::atan2(target.y - pose.y, target.x - pose.x);
    const double error = angleDiff(pose.theta, bearing);
    if (std::abs(error) > params().turn_tolerance) {
      step.command = turnTowards(error);
      return step;
    }
    turning_ = false;
  }
  step.command = postureRegulationLaw(e, params_.gains);
  return step;
}

}  // namespace tb3_fsr

#include "tb3_fsr/control/tracking_controller.h"

#include <algorithm>
#include <cmath>

namespace tb3_fsr {

std::string validate(const TrackingParams& p, const VelocityLimits& limits) {
  if (std::string why = validate(p.gains); !why.empty()) return why;
  if (std::string why = validate(p.trajectory); !why.empty()) return why;
  if (!std::isfinite(p.switch_distance) || p.switch_distance <= 0.0) return "switch_distance must be > 0";
  if (!std::isfinite(p.settle_timeout) || p.settle_timeout <= 0.0) return "settle_timeout must be > 0";
  // B's speed on lines must be drivable, and on arcs omega = speed / b must be within the limits.
  if (p.trajectory.max_speed > limits.max_linear) return "trajectory max_speed exceeds the robot's max_linear";
  if (p.trajectory.max_turn_rate > limits.max_angular)
    return "trajectory max_turn_rate exceeds the robot's max_angular";
  if (limits.half_wheel_separation * p.trajectory.max_turn_rate > limits.max_wheel_rim)
    return "trajectory max_turn_rate exceeds the wheel limit";
  return {};
}

IoLinearizationController::IoLinearizationController(const PathControllerParams& common,
                                                     const TrackingParams& params)
    : PathController("iofl", common), params_(params) {}

void IoLinearizationController::startRoute(const Pose2D& pose, const std::vector<Pose2D>& targets) {
  trajectory_ = std::make_unique<OutputTrajectory>(pose, targets, params_.gains.b, params_.trajectory);
  time_ = 0.0;
}

PathController::RouteStep IoLinearizationController::driveRoute(const Pose2D& pose, double dt) {
  RouteStep step;
  time_ += dt;
  const TrajectorySample s = trajectory_->sample(time_);
  const Point2D b = outputPoint(pose, params_.gains.b);
  step.target = trajectory_->targetAt(time_);
  step.desired = s.axle;
  step.b_point = b;
  step.b_reference = s.position;
  step.b_reference_velocity = s.velocity;
  step.b_error = distance(b, s.position);
  const double overtime = time_ - trajectory_->duration();
  if (overtime >= 0.0 && step.b_error < params_.switch_distance) {
    step.done = true;
    return step;
  }
  if (overtime > params_.settle_timeout) {
    step.failure = "point B did not reach the end of the trajectory within " +
                   std::to_string(params_.settle_timeout) + " s (error " + std::to_string(step.b_error) + " m)";
    return step;
  }
  step.command = ioLinearizationLaw(pose, s.position, s.velocity, params_.gains);
  return step;
}

}  // namespace tb3_fsr

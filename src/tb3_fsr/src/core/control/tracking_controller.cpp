#include "tb3_fsr/control/tracking_controller.h"

#include <algorithm>
#include <cmath>

#include "tb3_fsr/control/continuous_trajectory.h"
#include "tb3_fsr/control/polyline_trajectory.h"

namespace tb3_fsr {

bool parseReferenceKind(const std::string& name, ReferenceKind& kind) {
  if (name == "continuous") kind = ReferenceKind::kContinuous;
  else if (name == "polyline") kind = ReferenceKind::kPolyline;
  else return false;
  return true;
}

const char* toString(ReferenceKind kind) { return kind == ReferenceKind::kPolyline ? "polyline" : "continuous"; }

std::string validate(const TrackingParams& p, const VelocityLimits& limits, const AccelerationLimits& accel) {
  if (std::string why = validate(p.gains); !why.empty()) return why;
  if (std::string why = validate(p.trajectory); !why.empty()) return why;
  if (std::string why = validate(p.blend); !why.empty()) return why;
  if (!std::isfinite(p.switch_distance) || p.switch_distance <= 0.0) return "switch_distance must be > 0";
  if (!std::isfinite(p.switch_radius) || p.switch_radius < 0.0) return "switch_radius must be >= 0";
  if (!std::isfinite(p.settle_timeout) || p.settle_timeout <= 0.0) return "settle_timeout must be > 0";
  if (!std::isfinite(p.polyline_speed) || p.polyline_speed <= 0.0) return "polyline_speed must be > 0";
  if (p.polyline_speed > limits.max_linear) return "polyline_speed exceeds the robot's max_linear";
  const TrajectoryLimits& t = p.trajectory;
  if (t.max_speed > limits.max_linear) return "trajectory max_speed exceeds the robot's max_linear";
  if (t.max_wheel_rim > limits.max_wheel_rim) return "trajectory max_wheel_rim exceeds the robot's max_wheel_rim";
  if (t.max_turn_rate > limits.max_angular) return "trajectory max_turn_rate exceeds the robot's max_angular";
  // Turns on the spot run at max_turn_rate.
  if (limits.half_wheel_separation * t.max_turn_rate > t.max_wheel_rim)
    return "trajectory max_turn_rate exceeds its max_wheel_rim on the spot";
  if (t.max_acceleration > accel.max_linear) return "trajectory max_acceleration exceeds the robot's max_linear_accel";
  if (t.max_turn_acceleration > accel.max_angular)
    return "trajectory max_turn_acceleration exceeds the robot's max_angular_accel";
  return {};
}

IoLinearizationController::IoLinearizationController(const PathControllerParams& common,
                                                     const TrackingParams& params)
    : PathController("iofl", common), params_(params) {}

void IoLinearizationController::startRoute(const Pose2D& pose, const std::vector<Pose2D>& targets) {
  if (params_.reference == ReferenceKind::kPolyline)
    trajectory_ = std::make_unique<PolylineTrajectory>(pose, targets, params_.polyline_speed);
  else
    trajectory_ = std::make_unique<ContinuousTrajectory>(pose, targets, params_.gains.b, params_.trajectory,
                                                         params().limits.half_wheel_separation, params_.blend,
                                                         check_);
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
  if ((overtime >= 0.0 && step.b_error < params_.switch_distance) ||
      (params_.switch_radius > 0.0 && distance(pose, goal()) < params_.switch_radius)) {
    step.done = true;
    return step;
  }
  if (overtime > params_.settle_timeout) {
    step.failure = "point B did not reach the end of the trajectory within " +
                   std::to_string(params_.settle_timeout) + " s (error " + std::to_string(step.b_error) + " m)";
    return step;
  }
  // The command is held until the next step (about dt later): its feed-forward is the secant of y_d over that
  // step, which brings B to where the reference will be; y_d_dot at the step's start lags a dt / (2 k) behind an
  // accelerating reference (0.6 mm at 0.5 m/s^2 and 100 Hz).
  Point2D feedforward = s.velocity;
  if (dt > 0.0) {
    const Point2D next = trajectory_->sample(time_ + dt).position;
    feedforward = {(next.x - s.position.x) / dt, (next.y - s.position.y) / dt};
  }
  step.command = ioLinearizationLaw(pose, s.position, feedforward, params_.gains);
  return step;
}

}  // namespace tb3_fsr

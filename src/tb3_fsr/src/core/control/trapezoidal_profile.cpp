#include "tb3_fsr/control/trapezoidal_profile.h"

#include <algorithm>
#include <cmath>

namespace tb3_fsr {

TrapezoidalProfile::TrapezoidalProfile(double distance, double max_speed, double max_acceleration)
    : distance_(std::max(0.0, distance)), acceleration_(max_acceleration) {
  // Triangle when the distance does not allow reaching max_speed.
  peak_speed_ = std::min(max_speed, std::sqrt(distance_ * acceleration_));
  ramp_time_ = peak_speed_ / acceleration_;
  const double cruise = peak_speed_ > 0.0 ? (distance_ - peak_speed_ * ramp_time_) / peak_speed_ : 0.0;
  duration_ = 2.0 * ramp_time_ + std::max(0.0, cruise);
}

double TrapezoidalProfile::position(double t) const {
  t = std::clamp(t, 0.0, duration_);
  if (t <= ramp_time_) return 0.5 * acceleration_ * t * t;
  const double braking = duration_ - ramp_time_;
  if (t <= braking) return 0.5 * peak_speed_ * ramp_time_ + peak_speed_ * (t - ramp_time_);
  const double left = duration_ - t;
  return distance_ - 0.5 * acceleration_ * left * left;
}

double TrapezoidalProfile::speed(double t) const {
  if (t <= 0.0 || t >= duration_) return 0.0;
  if (t <= ramp_time_) return acceleration_ * t;
  if (t <= duration_ - ramp_time_) return peak_speed_;
  return acceleration_ * (duration_ - t);
}

}  // namespace tb3_fsr

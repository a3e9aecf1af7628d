#include "tb3_fsr/common/limits.h"

#include <algorithm>
#include <cmath>

namespace tb3_fsr {

std::string validate(const VelocityLimits& l) {
  for (double x : {l.max_linear, l.max_angular, l.max_wheel_rim, l.half_wheel_separation})
    if (!std::isfinite(x) || x <= 0.0) return "velocity limits must be finite and > 0";
  return {};
}

std::string validate(const AccelerationLimits& l) {
  for (double x : {l.max_linear, l.max_angular})
    if (!std::isfinite(x) || x <= 0.0) return "acceleration limits must be finite and > 0";
  return {};
}

double wheelRimSpeed(const Twist2D& t, const VelocityLimits& l) {
  return std::abs(t.v) + l.half_wheel_separation * std::abs(t.omega);
}

double maxTurnRateOnTheSpot(const VelocityLimits& l) {
  return std::min(l.max_angular, l.max_wheel_rim / l.half_wheel_separation);
}

bool withinLimits(const Twist2D& t, const VelocityLimits& l, double tol) {
  return isFinite(t) && std::abs(t.v) <= l.max_linear + tol && std::abs(t.omega) <= l.max_angular + tol &&
         wheelRimSpeed(t, l) <= l.max_wheel_rim + tol;
}

bool withinAcceleration(const Twist2D& from, const Twist2D& to, double dt, const AccelerationLimits& l,
                        double tol) {
  return isFinite(from) && isFinite(to) && dt > 0.0 && std::abs(to.v - from.v) <= l.max_linear * dt + tol &&
         std::abs(to.omega - from.omega) <= l.max_angular * dt + tol;
}

LimitedTwist limitTwist(const Twist2D& t, const VelocityLimits& l) {
  if (!isFinite(t)) return {{0.0, 0.0}, true, 0.0};
  double scale = 1.0;
  if (std::abs(t.v) > l.max_linear) scale = std::min(scale, l.max_linear / std::abs(t.v));
  if (std::abs(t.omega) > l.max_angular) scale = std::min(scale, l.max_angular / std::abs(t.omega));
  const double rim = wheelRimSpeed(t, l);
  if (rim > l.max_wheel_rim) scale = std::min(scale, l.max_wheel_rim / rim);
  if (scale >= 1.0) return {t, false, 1.0};
  return {{t.v * scale, t.omega * scale}, true, scale};
}

LimitedTwist limitAcceleration(const Twist2D& target, const Twist2D& current, double dt,
                               const AccelerationLimits& l) {
  if (!isFinite(target) || !isFinite(current)) return {{0.0, 0.0}, true, 0.0};
  const double dv = target.v - current.v, dw = target.omega - current.omega;
  if (dv == 0.0 && dw == 0.0) return {target, false, 1.0};
  if (!(dt > 0.0) || !std::isfinite(dt)) return {current, true, 0.0};
  double scale = 1.0;
  if (std::abs(dv) > l.max_linear * dt) scale = std::min(scale, l.max_linear * dt / std::abs(dv));
  if (std::abs(dw) > l.max_angular * dt) scale = std::min(scale, l.max_angular * dt / std::abs(dw));
  if (scale >= 1.0) return {target, false, 1.0};
  return {{current.v + scale * dv, current.omega + scale * dw}, true, scale};
}

}  // namespace tb3_fsr

#include "tb3_fsr/control/posture_regulation.h"

#include <cmath>

namespace tb3_fsr {

std::string validate(const PostureGains& g) {
  for (double k : {g.k1, g.k2, g.k3})
    if (!std::isfinite(k) || k <= 0.0) return "posture gains k1, k2, k3 must be finite and > 0";
  return {};
}

PolarError polarError(const Pose2D& pose, const Pose2D& desired) {
  const Pose2D r = relative(desired, pose);
  PolarError e;
  e.rho = std::hypot(r.x, r.y);
  e.gamma = normalizeAngle(std::atan2(r.y, r.x) - r.theta + M_PI);
  e.delta = normalizeAngle(e.gamma + r.theta);
  return e;
}

double sinCosOverGamma(double gamma) {
  const double x = 2.0 * gamma;
  // Below 1e-4 the Taylor series 1 - x^2/6 is exact to double precision.
  if (std::abs(x) < 1e-4) return 1.0 - x * x / 6.0;
  return std::sin(x) / x;
}

Twist2D postureRegulationLaw(const PolarError& e, const PostureGains& g) {
  return {g.k1 * e.rho * std::cos(e.gamma),
          g.k2 * e.gamma + g.k1 * sinCosOverGamma(e.gamma) * (e.gamma + g.k3 * e.delta)};
}

double postureLyapunov(const PolarError& e, double k3) {
  return 0.5 * (e.rho * e.rho + e.gamma * e.gamma + k3 * e.delta * e.delta);
}

}  // namespace tb3_fsr

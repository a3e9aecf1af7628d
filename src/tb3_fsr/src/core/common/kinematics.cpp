#include "tb3_fsr/common/kinematics.h"

#include <cmath>

namespace tb3_fsr {

Twist2D wheelsToTwist(const WheelSpeeds& w, const DriveGeometry& g) {
  return {g.wheel_radius * (w.right + w.left) / 2.0, g.wheel_radius * (w.right - w.left) / g.wheel_separation};
}

WheelSpeeds twistToWheels(const Twist2D& t, const DriveGeometry& g) {
  const double half = t.omega * g.wheel_separation / 2.0;
  return {(t.v + half) / g.wheel_radius, (t.v - half) / g.wheel_radius};
}

Pose2D integrateArc(const Pose2D& p, const Twist2D& t, double dt) {
  const double dtheta = t.omega * dt;
  if (std::abs(dtheta) < 1e-9) {
    // Second-order term keeps the straight-line limit smooth as omega -> 0.
    const double mid = p.theta + 0.5 * dtheta;
    return {p.x + t.v * dt * std::cos(mid), p.y + t.v * dt * std::sin(mid), normalizeAngle(p.theta + dtheta)};
  }
  const double r = t.v / t.omega;
  const double theta1 = p.theta + dtheta;
  return {p.x + r * (std::sin(theta1) - std::sin(p.theta)), p.y - r * (std::cos(theta1) - std::cos(p.theta)),
          normalizeAngle(theta1)};
}

bool isFinite(const Twist2D& t) { return std::isfinite(t.v) && std::isfinite(t.omega); }

}  // namespace tb3_fsr

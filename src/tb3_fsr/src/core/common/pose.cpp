#include "tb3_fsr/common/pose.h"

namespace tb3_fsr {

double normalizeAngle(double angle) {
  double a = std::remainder(angle, 2.0 * M_PI);  // [-pi, pi]
  if (a <= -M_PI) a += 2.0 * M_PI;
  return a;
}

Pose2D compose(const Pose2D& a, const Pose2D& b) {
  const double c = std::cos(a.theta), s = std::sin(a.theta);
  return {a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, normalizeAngle(a.theta + b.theta)};
}

Pose2D inverse(const Pose2D& p) {
  const double c = std::cos(p.theta), s = std::sin(p.theta);
  return {-c * p.x - s * p.y, s * p.x - c * p.y, normalizeAngle(-p.theta)};
}

Pose2D relative(const Pose2D& frame, const Pose2D& p) { return compose(inverse(frame), p); }

bool isFinite(const Pose2D& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta); }

}  // namespace tb3_fsr

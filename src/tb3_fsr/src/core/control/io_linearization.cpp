#include "tb3_fsr/control/io_linearization.h"

#include <cmath>

namespace tb3_fsr {

std::string validate(const IoLinearizationGains& g) {
  for (double k : {g.k1, g.k2, g.b})
    if (!std::isfinite(k) || k <= 0.0) return "tracking gains k1, k2 and the offset b must be finite and > 0";
  return {};
}

Point2D outputPoint(const Pose2D& pose, double b) {
  return {pose.x + b * std::cos(pose.theta), pose.y + b * std::sin(pose.theta)};
}

Eigen::Matrix2d decouplingMatrix(double theta, double b) {
  const double c = std::cos(theta), s = std::sin(theta);
  Eigen::Matrix2d t;
  t << c, -b * s, s, b * c;
  return t;
}

Eigen::Matrix2d inverseDecouplingMatrix(double theta, double b) {
  const double c = std::cos(theta), s = std::sin(theta);
  Eigen::Matrix2d t;
  t << c, s, -s / b, c / b;
  return t;
}

Twist2D ioLinearizationLaw(const Pose2D& pose, const Point2D& ref, const Point2D& ref_velocity,
                           const IoLinearizationGains& g) {
  const Point2D y = outputPoint(pose, g.b);
  const Eigen::Vector2d u(ref_velocity.x + g.k1 * (ref.x - y.x), ref_velocity.y + g.k2 * (ref.y - y.y));
  const Eigen::Vector2d cmd = inverseDecouplingMatrix(pose.theta, g.b) * u;
  return {cmd.x(), cmd.y()};
}

}  // namespace tb3_fsr

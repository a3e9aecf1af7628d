#include "tb3_sim2d/robot.h"

#include <algorithm>

namespace tb3_sim2d {

Motion moveUntilContact(const World& world, const Pose2D& pose, const Twist2D& twist, double dt, double radius,
                        double tolerance) {
  const Pose2D end = tb3_fsr::integrateArc(pose, twist, dt);
  if (!world.discCollides({end.x, end.y}, radius)) return {end, 1.0, false};
  if (world.discCollides({pose.x, pose.y}, radius)) return {pose, 0.0, true};
  // free at `lo`, colliding at `hi`: the contact lies between (steps are short, so the first contact is
  // the only one along the arc).
  double lo = 0.0, hi = 1.0;
  // Bisect until the uncertain part of the path (of the centre, or of the rim when turning) is shorter
  // than `tolerance` metres.
  const double path = std::max(std::abs(twist.v), std::abs(twist.omega) * radius) * dt;
  while ((hi - lo) * path > tolerance) {
    const double mid = 0.5 * (lo + hi);
    const Pose2D p = tb3_fsr::integrateArc(pose, twist, mid * dt);
    (world.discCollides({p.x, p.y}, radius) ? hi : lo) = mid;
  }
  return {tb3_fsr::integrateArc(pose, twist, lo * dt), lo, true};
}

}  // namespace tb3_sim2d

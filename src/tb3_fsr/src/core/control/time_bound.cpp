#include "tb3_fsr/control/time_bound.h"

#include <cmath>

#include "tb3_fsr/common/path.h"

namespace tb3_fsr {

double lowerBoundTime(const Pose2D& start, const std::vector<Pose2D>& targets, const VelocityLimits& limits) {
  double length = 0.0, turns = 0.0;
  Point2D at = position(start);
  double heading = start.theta;
  for (const Pose2D& t : targets) {
    const Point2D to = position(t);
    const double d = distance(at, to);
    if (d < kMinSegmentLength) continue;
    const double direction = std::atan2(to.y - at.y, to.x - at.x);
    turns += std::abs(angleDiff(direction, heading));
    length += d;
    at = to;
    heading = direction;
  }
  if (!targets.empty()) turns += std::abs(angleDiff(targets.back().theta, heading));
  return length / limits.max_linear + turns / limits.max_angular;
}

}  // namespace tb3_fsr

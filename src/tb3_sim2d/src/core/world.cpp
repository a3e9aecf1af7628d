#include "tb3_sim2d/world.h"

namespace tb3_sim2d {

std::vector<double> World::castRays(const Point2D& origin, double first_angle, double increment, int count,
                                    double max_range) const {
  std::vector<double> ranges(count > 0 ? count : 0);
  for (int i = 0; i < count; ++i) ranges[i] = castRay(origin, first_angle + i * increment, max_range);
  return ranges;
}

double World::clearance(const Point2D& p, double max_distance, double tolerance) const {
  if (!discCollides(p, max_distance)) return max_distance;
  double lo = 0.0, hi = max_distance;  // free up to lo, an obstacle within hi
  while (hi - lo > tolerance) {
    const double mid = 0.5 * (lo + hi);
    (discCollides(p, mid) ? hi : lo) = mid;
  }
  return lo;
}

}  // namespace tb3_sim2d

#include "tb3_sim2d/world.h"

namespace tb3_sim2d {

std::vector<double> World::castRays(const Point2D& origin, double first_angle, double increment, int count,
                                    double max_range) const {
  std::vector<double> ranges(count > 0 ? count : 0);
  for (int i = 0; i < count; ++i) ranges[i] = castRay(origin, first_angle + i * increment, max_range);
  return ranges;
}

}  // namespace tb3_sim2d

#include "tb3_fsr/navigation/path_blockage.h"

#include <algorithm>
#include <cmath>

#include "tb3_fsr/common/path.h"
#include "tb3_fsr/planning/costmap.h"

namespace tb3_fsr {

Blockage findBlockage(const OccupancyGrid& costmap, const Point2D& robot, const std::vector<Point2D>& route,
                      const BlockageCheck& check) {
  Blockage b;
  const std::vector<Point2D> rest = remainingPolyline(robot, route);
  if (rest.empty() || costmap.empty()) return b;
  const double step = 0.5 * costmap.resolution;
  bool escaping = true;  // no free cell met yet
  double along = 0.0;
  // True when the sample p, `along` m down the path, is blocked.
  const auto blocked = [&](const Point2D& p) {
    const Cell c = costmap.worldToCell(p.x, p.y);
    if (!costmap.contains(c)) return true;
    const int8_t v = costmap.at(c);
    if (v == Costmap::kLethalValue) return true;
    if (v < 0) return check.unknown_blocks;
    if (v >= Costmap::kInflatedValue) return !(escaping && distance(p, robot) <= check.escape);
    escaping = false;
    return false;
  };
  const auto hit = [&](const Point2D& p) {
    b.blocked = true;
    b.distance = along;
    b.at = p;
    return b;
  };
  if (blocked(rest.front())) return hit(rest.front());
  for (std::size_t i = 1; i < rest.size(); ++i) {
    const Point2D a = rest[i - 1], e = rest[i];
    const double len = distance(a, e);
    const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
    for (int k = 1; k <= n; ++k) {
      const double u = static_cast<double>(k) / n;
      const Point2D p{a.x + u * (e.x - a.x), a.y + u * (e.y - a.y)};
      const double at = along + u * len;
      if (at > check.look_ahead) return b;
      if (blocked(p)) {
        along = at;
        return hit(p);
      }
    }
    along += len;
  }
  return b;
}

}  // namespace tb3_fsr

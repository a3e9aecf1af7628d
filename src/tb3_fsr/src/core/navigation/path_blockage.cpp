#include "tb3_fsr/navigation/path_blockage.h"

#include <algorithm>
#include <cmath>

#include "tb3_fsr/common/path.h"
#include "tb3_fsr/planning/costmap.h"

namespace tb3_fsr {

namespace {

// An obstacle cell (a blocking unknown one, or off the map) closer than `radius` m to cell c, centre to centre.
bool obstacleWithin(const OccupancyGrid& costmap, const Cell& c, double radius, bool unknown_blocks) {
  const double r = radius / costmap.resolution;
  const double r2 = r * r - 1e-6;  // a cell exactly `radius` away is not closer
  const int n = static_cast<int>(std::ceil(r));
  for (int dy = -n; dy <= n; ++dy)
    for (int dx = -n; dx <= n; ++dx) {
      if (dx * dx + dy * dy >= r2) continue;
      const Cell o{c.x + dx, c.y + dy};
      if (!costmap.contains(o)) return true;
      const int8_t v = costmap.at(o);
      if (v == Costmap::kLethalValue || (v < 0 && unknown_blocks)) return true;
    }
  return false;
}

}  // namespace

Blockage findBlockage(const OccupancyGrid& costmap, const Point2D& robot, const std::vector<Point2D>& route,
                      const BlockageCheck& check, const std::vector<Point2D>& moving) {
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
    const auto movingWithin = [&] {
      return std::any_of(moving.begin(), moving.end(),
                         [&](const Point2D& m) { return distance(m, p) < check.mover_clearance; });
    };
    if (v >= Costmap::kInflatedValue &&
        (!std::isfinite(check.keep_clearance) || movingWithin() ||
         obstacleWithin(costmap, c, check.keep_clearance, check.unknown_blocks)))
      return !(escaping && distance(p, robot) <= check.escape);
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

bool discFree(const OccupancyGrid& costmap, const Point2D& at, double radius) {
  if (costmap.empty()) return false;
  const Cell lo = costmap.worldToCell(at.x - radius, at.y - radius);
  const Cell hi = costmap.worldToCell(at.x + radius, at.y + radius);
  const double half = 0.5 * costmap.resolution;
  for (int y = lo.y; y <= hi.y; ++y)
    for (int x = lo.x; x <= hi.x; ++x) {
      const Cell c{x, y};
      const Point2D centre = costmap.cellToWorld(c);
      const double dx = std::max(0.0, std::abs(at.x - centre.x) - half);
      const double dy = std::max(0.0, std::abs(at.y - centre.y) - half);
      if (std::hypot(dx, dy) > radius) continue;
      if (!costmap.contains(c) || costmap.at(c) < 0 || costmap.at(c) == Costmap::kLethalValue) return false;
    }
  return true;
}

std::optional<Point2D> centreOfMarksWithin(const std::vector<Point2D>& marks, const Point2D& around, double radius) {
  Point2D sum;
  int n = 0;
  for (const Point2D& m : marks) {
    if (distance(m, around) > radius) continue;
    sum.x += m.x, sum.y += m.y;
    ++n;
  }
  if (n == 0) return std::nullopt;
  return Point2D{sum.x / n, sum.y / n};
}

MovingMarks findMovingMarks(const std::vector<Point2D>& marks, const Pose2D& robot, const std::vector<Point2D>& route,
                            const Blockage& blockage, const MoverCheck& movers) {
  MovingMarks out;
  const Point2D at{robot.x, robot.y};
  const std::vector<Point2D> ahead = remainingPolyline(at, route);
  const Point2D forward{std::cos(robot.theta), std::sin(robot.theta)};
  double nearest = movers.yield_distance;
  for (const Point2D& m : marks) {
    out.at_blockage = out.at_blockage || (blockage.blocked && distance(m, blockage.at) <= movers.mover_radius);
    const bool by_path = !ahead.empty() && distanceToPolyline(m, ahead) <= movers.mover_radius;
    const double d = distance(m, at);
    // In front of the robot only: one coming from behind is not waited for.
    const bool in_front = (m.x - at.x) * forward.x + (m.y - at.y) * forward.y > 0.0;
    if (by_path && in_front && d <= nearest) {
      nearest = d;
      out.close_ahead = true;
      out.nearest_ahead = m;
    }
  }
  if (const std::optional<Point2D> centre = centreOfMarksWithin(marks, at, movers.next_to)) {
    out.next_to_robot = true;
    out.next_to_at = *centre;
  }
  return out;
}

}  // namespace tb3_fsr

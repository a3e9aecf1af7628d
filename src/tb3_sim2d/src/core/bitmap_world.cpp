#include "tb3_sim2d/bitmap_world.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace tb3_sim2d {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

BitmapWorld::BitmapWorld(const tb3_fsr::OccupancyGrid& grid, int occupied_threshold) : grid_(grid) {
  if (grid_.empty() || grid_.data.size() != static_cast<std::size_t>(grid_.width) * grid_.height)
    throw std::invalid_argument("a bitmap world needs a non-empty grid with width * height cells");
  if (!(grid_.resolution > 0.0)) throw std::invalid_argument("a bitmap world needs a positive resolution");
  if (std::abs(grid_.origin.theta) > 1e-9)
    throw std::invalid_argument("bitmap worlds with a rotated origin (yaw != 0) are not supported");
  obstacle_.resize(grid_.data.size());
  for (std::size_t i = 0; i < grid_.data.size(); ++i)
    obstacle_[i] = grid_.data[i] < 0 || grid_.data[i] >= occupied_threshold;
}

Bounds BitmapWorld::bounds() const {
  return {{grid_.origin.x, grid_.origin.y},
          {grid_.origin.x + grid_.width * grid_.resolution, grid_.origin.y + grid_.height * grid_.resolution}};
}

double BitmapWorld::castRay(const Point2D& o, double angle, double max_range) const {
  const double res = grid_.resolution;
  const double gx = (o.x - grid_.origin.x) / res, gy = (o.y - grid_.origin.y) / res;
  int cx = static_cast<int>(std::floor(gx)), cy = static_cast<int>(std::floor(gy));
  if (isObstacle(cx, cy)) return 0.0;
  const double dx = std::cos(angle), dy = std::sin(angle);
  const int sx = dx > 0.0 ? 1 : -1, sy = dy > 0.0 ? 1 : -1;
  // Distances (m) along the ray to the next vertical / horizontal cell boundary, and between boundaries.
  double next_x = dx != 0.0 ? ((cx + (sx > 0 ? 1 : 0)) - gx) * res / dx : kInf;
  double next_y = dy != 0.0 ? ((cy + (sy > 0 ? 1 : 0)) - gy) * res / dy : kInf;
  const double step_x = dx != 0.0 ? res / std::abs(dx) : kInf;
  const double step_y = dy != 0.0 ? res / std::abs(dy) : kInf;
  // Far from the grid's edges the cells within range need no bounds checks.
  const int reach = static_cast<int>(std::ceil(max_range / res)) + 2;
  const bool inside = cx - reach >= 0 && cy - reach >= 0 && cx + reach < grid_.width && cy + reach < grid_.height;
  std::size_t index = static_cast<std::size_t>(cy) * grid_.width + cx;
  const std::ptrdiff_t row = sy * static_cast<std::ptrdiff_t>(grid_.width);
  while (true) {
    double t;
    if (next_x < next_y) {
      t = next_x;
      next_x += step_x;
      cx += sx;
      index += sx;
    } else {
      t = next_y;
      next_y += step_y;
      cy += sy;
      index += row;
    }
    if (t > max_range) return kInf;
    if (inside ? obstacle_[index] != 0 : isObstacle(cx, cy)) return t;  // outside the grid is an obstacle
  }
}

bool BitmapWorld::discCollides(const Point2D& c, double radius) const {
  const double res = grid_.resolution;
  const double ox = grid_.origin.x, oy = grid_.origin.y;
  const int x0 = static_cast<int>(std::floor((c.x - radius - ox) / res));
  const int x1 = static_cast<int>(std::floor((c.x + radius - ox) / res));
  const int y0 = static_cast<int>(std::floor((c.y - radius - oy) / res));
  const int y1 = static_cast<int>(std::floor((c.y + radius - oy) / res));
  const double r2 = radius * radius;
  for (int cy = y0; cy <= y1; ++cy) {
    const double ylo = oy + cy * res;
    const double ey = c.y < ylo ? ylo - c.y : (c.y > ylo + res ? c.y - ylo - res : 0.0);
    for (int cx = x0; cx <= x1; ++cx) {
      if (!isObstacle(cx, cy)) continue;
      const double xlo = ox + cx * res;
      const double ex = c.x < xlo ? xlo - c.x : (c.x > xlo + res ? c.x - xlo - res : 0.0);
      if (ex * ex + ey * ey < r2) return true;
    }
  }
  return false;
}

}  // namespace tb3_sim2d

#include "tb3_fsr/tools/random_obstacle_map.h"

#include <algorithm>
#include <cmath>

#include "tb3_fsr/common/random.h"

namespace tb3_fsr {

OccupancyGrid randomObstacleMap(const RandomObstacleMapParams& p) {
  const int n = static_cast<int>(std::lround(p.size / p.resolution));
  OccupancyGrid grid(n, n, p.resolution, Pose2D{-p.size / 2, -p.size / 2, 0.0}, OccupancyGrid::kFree);
  for (int i = 0; i < n; ++i) {
    grid.at({i, 0}) = grid.at({i, n - 1}) = grid.at({0, i}) = grid.at({n - 1, i}) = OccupancyGrid::kOccupied;
  }
  std::mt19937_64 rng(p.seed);
  for (int k = 0; k < p.obstacles; ++k) {
    const double cx = uniform(rng, 0.0, p.size), cy = uniform(rng, 0.0, p.size);
    const double ex = uniform(rng, p.min_extent, p.max_extent), ey = uniform(rng, p.min_extent, p.max_extent);
    const bool disc = k % 2 == 1;
    const double half_x = ex / 2, half_y = disc ? ex / 2 : ey / 2;
    const int x0 = std::max(0, static_cast<int>((cx - half_x) / p.resolution));
    const int x1 = std::min(n - 1, static_cast<int>((cx + half_x) / p.resolution));
    const int y0 = std::max(0, static_cast<int>((cy - half_y) / p.resolution));
    const int y1 = std::min(n - 1, static_cast<int>((cy + half_y) / p.resolution));
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const double dx = (x + 0.5) * p.resolution - cx, dy = (y + 0.5) * p.resolution - cy;
        if (!disc || dx * dx + dy * dy <= half_x * half_x) grid.at({x, y}) = OccupancyGrid::kOccupied;
      }
    }
  }
  return grid;
}

}  // namespace tb3_fsr

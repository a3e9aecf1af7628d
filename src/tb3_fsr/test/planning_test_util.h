// Helpers of the planning gtests: grids drawn as text and an independent (dense sampling) path check.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "tb3_fsr/planning/costmap.h"

namespace tb3_fsr::test {

// Rows top to bottom as in a picture: '#' occupied, '?' unknown, anything else free.
inline OccupancyGrid gridFromText(const std::vector<std::string>& rows, double resolution = 0.05) {
  const int h = static_cast<int>(rows.size()), w = static_cast<int>(rows.front().size());
  OccupancyGrid g(w, h, resolution, Pose2D{0.0, 0.0, 0.0}, OccupancyGrid::kFree);
  for (int r = 0; r < h; ++r) {
    for (int x = 0; x < w; ++x) {
      const char c = rows[r][x];
      g.at({x, h - 1 - r}) = c == '#' ? OccupancyGrid::kOccupied : c == '?' ? OccupancyGrid::kUnknown : OccupancyGrid::kFree;
    }
  }
  return g;
}

// A rectangle of `value` over cells [x0, x1) x [y0, y1).
inline void fill(OccupancyGrid& g, int x0, int y0, int x1, int y1, int8_t value) {
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) g.at({x, y}) = value;
}

// Samples every segment at 1/50 of a cell: each sample must lie in a free cell. Independent of the
// costmap's own traversal.
inline ::testing::AssertionResult denselyFree(const Costmap& costmap, const std::vector<Point2D>& path) {
  const double step = costmap.resolution() / 50.0;
  for (size_t i = 1; i < path.size(); ++i) {
    const Point2D a = path[i - 1], b = path[i];
    const int n = std::max(1, static_cast<int>(std::ceil(distance(a, b) / step)));
    for (int k = 0; k <= n; ++k) {
      const Point2D p{a.x + (b.x - a.x) * k / n, a.y + (b.y - a.y) * k / n};
      if (!costmap.isFree(p)) {
        return ::testing::AssertionFailure() << "segment " << i << " crosses a blocked cell at (" << p.x << ", " << p.y << ")";
      }
    }
  }
  return ::testing::AssertionSuccess();
}

}  // namespace tb3_fsr::test

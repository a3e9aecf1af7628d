// A rectangle of grid cells, inclusive bounds: the part of a grid that an update touched.
#pragma once

#include <algorithm>

#include "tb3_fsr/common/occupancy_grid.h"

namespace tb3_fsr {

struct GridWindow {
  int min_x = 0, min_y = 0;
  int max_x = -1, max_y = -1;  // max < min: empty

  bool empty() const { return max_x < min_x || max_y < min_y; }
  int width() const { return empty() ? 0 : max_x - min_x + 1; }
  int height() const { return empty() ? 0 : max_y - min_y + 1; }
  bool contains(const Cell& c) const { return c.x >= min_x && c.x <= max_x && c.y >= min_y && c.y <= max_y; }

  void include(const Cell& c) {
    if (empty()) {
      min_x = max_x = c.x;
      min_y = max_y = c.y;
      return;
    }
    min_x = std::min(min_x, c.x), max_x = std::max(max_x, c.x);
    min_y = std::min(min_y, c.y), max_y = std::max(max_y, c.y);
  }
  void include(const GridWindow& w) {
    if (w.empty()) return;
    include(Cell{w.min_x, w.min_y});
    include(Cell{w.max_x, w.max_y});
  }
  // Grown by `cells` on every side and clipped to a width x height grid (an empty window stays empty).
  GridWindow grown(int cells, int width, int height) const {
    if (empty()) return *this;
    GridWindow g{std::max(0, min_x - cells), std::max(0, min_y - cells), std::min(width - 1, max_x + cells),
                 std::min(height - 1, max_y + cells)};
    return g;
  }
};

}  // namespace tb3_fsr

#include "tb3_fsr/tools/grid_search.h"

#include <cmath>

#include "tb3_fsr/common/path.h"
#include "tb3_fsr/planning/best_first_search.h"
#include "tb3_fsr/planning/shortcut.h"

namespace tb3_fsr {

GridSearchResult searchGrid16(const MotionCheck& check, const Point2D& start, const Point2D& goal) {
  static const int kMoves[16][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1},  {1, -1}, {-1, 1}, {-1, -1},
                                    {1, 2}, {2, 1},  {-1, 2}, {-2, 1}, {1, -2}, {2, -1}, {-1, -2}, {-2, -1}};
  const Costmap& costmap = check.costmap();
  const OccupancyGrid& grid = costmap.grid();
  GridSearchResult result;
  const Cell s = costmap.cellOf(start), t = costmap.cellOf(goal);
  if (!grid.contains(s) || !grid.contains(t) || !check.isValid(start) || !check.isValid(goal)) return result;
  const double res = grid.resolution;
  auto h = [&](int x, int y) {
    const double dx = x - t.x, dy = y - t.y;
    return std::sqrt(dx * dx + dy * dy) * res;
  };
  const int si = grid.index(s), ti = grid.index(t);
  // Float costs: one per cell, on maps of millions of cells.
  BestFirstSearch<float> search(grid.data.size(), si, h(s.x, s.y));
  for (int i; (i = search.next()) >= 0 && i != ti;) {
    const Cell c{i % grid.width, i / grid.width};
    // The start cell's moves leave from the start point itself (it may escape the inflation).
    const Point2D from = i == si ? start : costmap.grid().cellToWorld(c);
    for (const auto& m : kMoves) {
      const Cell nb{c.x + m[0], c.y + m[1]};
      if (!grid.contains(nb)) continue;
      const int j = grid.index(nb);
      if (search.closed(j)) continue;
      const float candidate = search.cost(i) + static_cast<float>(std::sqrt(m[0] * m[0] + m[1] * m[1]) * res);
      if (candidate >= search.cost(j)) continue;
      if (!check.isValid(from, grid.cellToWorld(nb))) continue;
      search.improve(j, i, candidate, h(nb.x, nb.y));
    }
  }
  result.expanded = search.expanded();
  const std::vector<int> cells = search.route(ti);
  if (cells.empty()) return result;
  result.grid_path.push_back(start);
  for (size_t k = 1; k + 1 < cells.size(); ++k) {
    result.grid_path.push_back(grid.cellToWorld(Cell{cells[k] % grid.width, cells[k] / grid.width}));
  }
  result.grid_path.push_back(goal);
  // The goal point lies in the goal cell, whose centre the search reached: check that last leg too.
  if (!check.isValid(result.grid_path[result.grid_path.size() - 2], goal)) return GridSearchResult{};
  result.path = stringPull(result.grid_path, check);
  result.length = pathLength(result.path);
  result.found = true;
  return result;
}

}  // namespace tb3_fsr

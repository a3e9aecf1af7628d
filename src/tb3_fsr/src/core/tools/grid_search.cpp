#include "tb3_fsr/tools/grid_search.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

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
  const size_t n = grid.data.size();
  const float inf = std::numeric_limits<float>::infinity();
  std::vector<float> g(n, inf);
  std::vector<int> parent(n, -1);
  std::vector<uint8_t> closed(n, 0);
  const double res = grid.resolution;
  auto h = [&](int x, int y) {
    const double dx = x - t.x, dy = y - t.y;
    return std::sqrt(dx * dx + dy * dy) * res;
  };
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  const int si = grid.index(s), ti = grid.index(t);
  g[si] = 0.0f;
  open.push({h(s.x, s.y), si});
  while (!open.empty()) {
    const int i = open.top().second;
    open.pop();
    if (closed[i]) continue;
    closed[i] = 1;
    ++result.expanded;
    if (i == ti) break;
    const Cell c{i % grid.width, i / grid.width};
    // The start cell's moves leave from the start point itself (it may escape the inflation).
    const Point2D from = i == si ? start : costmap.grid().cellToWorld(c);
    for (const auto& m : kMoves) {
      const Cell nb{c.x + m[0], c.y + m[1]};
      if (!grid.contains(nb)) continue;
      const int j = grid.index(nb);
      if (closed[j]) continue;
      const float candidate = g[i] + static_cast<float>(std::sqrt(m[0] * m[0] + m[1] * m[1]) * res);
      if (candidate >= g[j]) continue;
      if (!check.isValid(from, grid.cellToWorld(nb))) continue;
      g[j] = candidate;
      parent[j] = i;
      open.push({candidate + h(nb.x, nb.y), j});
    }
  }
  if (g[ti] == inf) return result;
  std::vector<int> cells;
  for (int i = ti; i != -1; i = parent[i]) cells.push_back(i);
  std::reverse(cells.begin(), cells.end());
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

#include "tb3_fsr/planning/astar.h"

#include <algorithm>
#include <limits>
#include <queue>
#include <stdexcept>

namespace tb3_fsr {

AStarResult aStar(const Roadmap& graph, int start, int goal, bool use_heuristic,
                  const std::function<bool(int, int)>& edge_valid) {
  if (start < 0 || goal < 0 || start >= graph.size() || goal >= graph.size()) {
    throw std::invalid_argument("aStar: start or goal is not a vertex of the graph");
  }
  const double inf = std::numeric_limits<double>::infinity();
  const int n = graph.size();
  std::vector<double> g(n, inf);
  std::vector<int> parent(n, -1);
  std::vector<char> closed(n, 0);
  auto h = [&](int v) { return use_heuristic ? planarDistance(graph.vertex(v), graph.vertex(goal)) : 0.0; };
  // The open list: (f, vertex); a vertex whose g improves is pushed again (its f updated) and stale
  // entries are skipped when popped.
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  AStarResult result;
  g[start] = 0.0;
  open.push({h(start), start});
  while (!open.empty()) {
    const int best = open.top().second;
    open.pop();
    if (closed[best]) continue;
    closed[best] = 1;
    ++result.expanded;
    if (best == goal) break;
    graph.forEachEdge(best, [&](const Roadmap::Edge& e) {
      const double candidate = g[best] + e.length;
      if (candidate < g[e.to]) {
        if (!e.checked && edge_valid && !edge_valid(best, e.to)) return;
        g[e.to] = candidate;
        parent[e.to] = best;  // re-parenting: a cheaper way in
        closed[e.to] = 0;     // with a consistent h never needed; keeps the search exact otherwise
        open.push({candidate + h(e.to), e.to});
      }
    });
  }
  if (g[goal] == inf) return result;
  result.found = true;
  result.cost = g[goal];
  for (int v = goal; v != -1; v = parent[v]) result.route.push_back(v);
  std::reverse(result.route.begin(), result.route.end());
  return result;
}

}  // namespace tb3_fsr

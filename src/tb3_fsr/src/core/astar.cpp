#include "tb3_fsr/astar.h"

#include <algorithm>
#include <limits>
#include <queue>
#include <stdexcept>

namespace tb3_fsr {

AStarResult aStar(const Roadmap& graph, int start, int goal, bool use_heuristic) {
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
    for (const Roadmap::Edge& e : graph.edges(best)) {
      const double candidate = g[best] + e.length;
      if (candidate < g[e.to]) {
        g[e.to] = candidate;
        parent[e.to] = best;  // re-parenting: a cheaper way in
        closed[e.to] = 0;     // with a consistent h never needed; keeps the search exact otherwise
        open.push({candidate + h(e.to), e.to});
      }
    }
  }
  if (g[goal] == inf) return result;
  result.found = true;
  result.cost = g[goal];
  for (int v = goal; v != -1; v = parent[v]) result.route.push_back(v);
  std::reverse(result.route.begin(), result.route.end());
  return result;
}

AStarResult lazyAStar(Roadmap& graph, int start, int goal, const std::function<bool(int, int)>& edge_valid) {
  while (true) {
    AStarResult r = aStar(graph, start, goal);
    bool valid = true;
    for (size_t i = 1; i < r.route.size(); ++i) {
      const int a = r.route[i - 1], b = r.route[i];
      if (graph.isChecked(a, b)) continue;
      if (edge_valid(a, b)) {
        graph.setChecked(a, b);
      } else {
        graph.removeEdge(a, b);  // every pass removes an edge: the loop ends
        valid = false;
      }
    }
    if (valid) return r;
  }
}

}  // namespace tb3_fsr

#include "tb3_fsr/planning/astar.h"

#include <stdexcept>

#include "tb3_fsr/planning/best_first_search.h"

namespace tb3_fsr {

AStarResult aStar(const Roadmap& graph, int start, int goal, bool use_heuristic,
                  const std::function<bool(int, int)>& edge_valid) {
  if (start < 0 || goal < 0 || start >= graph.size() || goal >= graph.size()) {
    throw std::invalid_argument("aStar: start or goal is not a vertex of the graph");
  }
  const int n = graph.size();
  std::vector<double> h_cache(n, -1.0);
  auto h = [&](int v) {
    if (h_cache[v] < 0.0) h_cache[v] = use_heuristic ? distance(graph.vertex(v), graph.vertex(goal)) : 0.0;
    return h_cache[v];
  };
  BestFirstSearch<double> search(n, start, h(start));
  // Whether the way into a vertex that the search holds ends in a candidate edge not checked yet.
  std::vector<char> unchecked(n, 0);
  // Candidate edges found invalid, by the vertex they lead to: one list per vertex in one array.
  std::vector<int> failed_head(n, -1), failed_next, failed_from;
  auto failed = [&](int v, int from) {
    for (int k = failed_head[v]; k >= 0; k = failed_next[k]) {
      if (failed_from[k] == from) return true;
    }
    return false;
  };
  auto offer = [&](int from, int to, const Roadmap::Edge& e) {
    const double candidate = search.cost(from) + e.length;
    if (!(candidate < search.cost(to))) return;
    search.improve(to, from, candidate, h(to));
    unchecked[to] = !e.checked && edge_valid ? 1 : 0;
  };
  AStarResult result;
  for (int v; (v = search.next()) >= 0;) {
    if (unchecked[v]) {
      unchecked[v] = 0;
      ++result.edges_checked;
      const int from = search.parent(v);
      if (!edge_valid(from, v)) {
        failed_from.push_back(from);
        failed_next.push_back(failed_head[v]);
        failed_head[v] = static_cast<int>(failed_from.size()) - 1;
        search.forget(v);
        // The next cheapest way in from the expanded vertices, the failed ones excepted.
        graph.forEachEdge(v, [&](const Roadmap::Edge& e) {
          if (search.closed(e.to) && !failed(v, e.to)) offer(e.to, v, e);
        });
        continue;
      }
    }
    if (v == goal) break;
    graph.forEachEdge(v, [&](const Roadmap::Edge& e) { offer(v, e.to, e); });
  }
  result.expanded = static_cast<int>(search.expanded());
  if (!search.reached(goal)) return result;
  result.found = true;
  result.cost = search.cost(goal);
  result.route = search.route(goal);
  return result;
}

}  // namespace tb3_fsr

#include "tb3_fsr/planning/astar.h"

#include <stdexcept>

#include "tb3_fsr/planning/best_first_search.h"

namespace tb3_fsr {

AStarResult aStar(const Roadmap& graph, int start, int goal, bool use_heuristic,
                  const std::function<bool(int, int)>& edge_valid) {
  if (start < 0 || goal < 0 || start >= graph.size() || goal >= graph.size()) {
    throw std::invalid_argument("aStar: start or goal is not a vertex of the graph");
  }
  auto h = [&](int v) { return use_heuristic ? planarDistance(graph.vertex(v), graph.vertex(goal)) : 0.0; };
  BestFirstSearch<double> search(graph.size(), start, h(start));
  AStarResult result;
  for (int best; (best = search.next()) >= 0 && best != goal;) {
    graph.forEachEdge(best, [&](const Roadmap::Edge& e) {
      const double candidate = search.cost(best) + e.length;
      if (candidate < search.cost(e.to)) {
        if (!e.checked && edge_valid && !edge_valid(best, e.to)) return;
        search.improve(e.to, best, candidate, h(e.to));
      }
    });
  }
  result.expanded = static_cast<int>(search.expanded());
  if (!search.reached(goal)) return result;
  result.found = true;
  result.cost = search.cost(goal);
  result.route = search.route(goal);
  return result;
}

}  // namespace tb3_fsr

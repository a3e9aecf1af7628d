#include "tb3_fsr/astar.h"

#include <algorithm>
#include <limits>
#include <queue>
#include <stdexcept>

namespace tb3_fsr {

namespace {

// An open-list entry: `vertex` reached from `from` at cost g; `unchecked` when that last edge is a candidate
// whose check waits until the entry comes first.
struct Entry {
  double f, g;
  int vertex, from;
  bool unchecked;
  bool operator>(const Entry& o) const { return f > o.f; }
};

}  // namespace

AStarResult aStar(const Roadmap& graph, int start, int goal, bool use_heuristic,
                  const std::function<bool(int, int)>& edge_valid) {
  if (start < 0 || goal < 0 || start >= graph.size() || goal >= graph.size()) {
    throw std::invalid_argument("aStar: start or goal is not a vertex of the graph");
  }
  const double inf = std::numeric_limits<double>::infinity();
  const int n = graph.size();
  std::vector<double> g(n, inf);            // best cost through checked edges
  // The one open way into each vertex that counts: the cheapest pushed, checked or not (older entries are stale).
  std::vector<double> pushed(n, inf);
  std::vector<int> pushed_from(n, -1);
  std::vector<double> expanded_at(n, inf);  // g at the last expansion
  std::vector<int> parent(n, -1);
  // Candidates into a vertex found invalid, by their other end: a list per vertex in one array.
  std::vector<int> failed_head(n, -1), failed_next, failed_from;
  auto failed = [&](int v, int from) {
    for (int k = failed_head[v]; k >= 0; k = failed_next[k]) {
      if (failed_from[k] == from) return true;
    }
    return false;
  };
  std::vector<double> h_cache(n, -1.0);
  auto h = [&](int v) {
    if (h_cache[v] < 0.0) h_cache[v] = use_heuristic ? planarDistance(graph.vertex(v), graph.vertex(goal)) : 0.0;
    return h_cache[v];
  };
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  // Offers `to` the way in from expanded `from`; only the cheapest pushed way into a vertex is kept open.
  auto offer = [&](int from, int to, double candidate, bool checked) {
    if (!(candidate < pushed[to]) || !(candidate < g[to])) return;
    const bool lazy = !checked && edge_valid;
    if (!lazy) g[to] = candidate, parent[to] = from;
    pushed[to] = candidate;
    pushed_from[to] = from;
    open.push({candidate + h(to), candidate, to, from, lazy});
  };
  AStarResult result;
  g[start] = pushed[start] = 0.0;
  open.push({h(start), 0.0, start, -1, false});
  while (!open.empty()) {
    const Entry top = open.top();
    open.pop();
    const int v = top.vertex;
    if (top.unchecked) {
      if (top.from != pushed_from[v] || top.g != pushed[v] || !(top.g < g[v])) continue;  // stale, or a checked way is as cheap
      ++result.edges_checked;
      if (!edge_valid(top.from, v)) {
        // The next cheapest way in from the expanded vertices, the failed ones excepted.
        failed_from.push_back(top.from);
        failed_next.push_back(failed_head[v]);
        failed_head[v] = static_cast<int>(failed_from.size()) - 1;
        pushed[v] = g[v];
        pushed_from[v] = parent[v];
        graph.forEachEdge(v, [&](const Roadmap::Edge& e) {
          if (expanded_at[e.to] == inf || failed(v, e.to)) return;
          offer(e.to, v, g[e.to] + e.length, e.checked);
        });
        continue;
      }
      g[v] = top.g;
      parent[v] = top.from;  // re-parenting: a cheaper way in
    } else if (top.g > g[v]) {
      continue;
    }
    // With a consistent h a vertex is expanded once; a cheaper g found later (inconsistent h) expands it again.
    if (!(g[v] < expanded_at[v])) continue;
    expanded_at[v] = g[v];
    ++result.expanded;
    if (v == goal) break;
    graph.forEachEdge(v, [&](const Roadmap::Edge& e) { offer(v, e.to, g[v] + e.length, e.checked); });
  }
  if (g[goal] == inf) return result;
  result.found = true;
  result.cost = g[goal];
  for (int v = goal; v != -1; v = parent[v]) result.route.push_back(v);
  std::reverse(result.route.begin(), result.route.end());
  return result;
}

}  // namespace tb3_fsr

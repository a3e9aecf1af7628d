// The one A* loop of the project: the open list, costs, parents and closed set of a best-first search over
// vertices 0..n-1, for the roadmap A* (astar.h) and the grid reference search (tools/grid_search.h). The caller
// expands each vertex next() hands out and calls improve() for every cheaper way it finds into a neighbour.
//   BestFirstSearch<double> search(n, start, h(start));
//   for (int v; (v = search.next()) >= 0 && v != goal;)
//     for each edge v -> u of cost c: if (search.cost(v) + c < search.cost(u)) search.improve(u, v, ..., h(u));
#pragma once

#include <algorithm>
#include <cstddef>
#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

namespace tb3_fsr {

template <typename Cost>
class BestFirstSearch {
 public:
  BestFirstSearch(std::size_t vertices, int start, double start_heuristic)
      : cost_(vertices, std::numeric_limits<Cost>::infinity()), parent_(vertices, -1), closed_(vertices, 0) {
    cost_[start] = Cost(0);
    open_.push({start_heuristic, start});
  }

  // The open vertex of least f = cost + h, closed on return; -1 when none is left. Entries made stale by a
  // later improve() are skipped.
  int next() {
    while (!open_.empty()) {
      const int v = open_.top().second;
      open_.pop();
      if (closed_[v]) continue;
      closed_[v] = 1;
      ++expanded_;
      return v;
    }
    return -1;
  }

  Cost cost(int v) const { return cost_[v]; }
  bool closed(int v) const { return closed_[v] != 0; }
  bool reached(int v) const { return cost_[v] != std::numeric_limits<Cost>::infinity(); }
  std::size_t expanded() const { return expanded_; }

  // A cheaper way into v from `from`: re-parents v, reopens it (never needed with a consistent h; keeps the
  // search exact otherwise) and queues it with f = cost + h.
  void improve(int v, int from, Cost cost, double heuristic) {
    cost_[v] = cost;
    parent_[v] = from;
    closed_[v] = 0;
    open_.push({static_cast<double>(cost) + heuristic, v});
  }

  // Vertices from the start to `goal`; empty when the goal was not reached.
  std::vector<int> route(int goal) const {
    std::vector<int> out;
    if (!reached(goal)) return out;
    for (int v = goal; v != -1; v = parent_[v]) out.push_back(v);
    std::reverse(out.begin(), out.end());
    return out;
  }

 private:
  using Entry = std::pair<double, int>;  // (f, vertex)
  std::vector<Cost> cost_;
  std::vector<int> parent_;
  std::vector<char> closed_;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open_;
  std::size_t expanded_ = 0;
};

}  // namespace tb3_fsr

// A* on a roadmap (seed section 2.3): best-first on f = g + h with the Euclidean distance to the goal as h
// (admissible for length-weighted edges), re-parenting a vertex whenever a cheaper g reaches it.
#pragma once

#include <functional>
#include <vector>

#include "tb3_fsr/planning/roadmap.h"

namespace tb3_fsr {

struct AStarResult {
  bool found = false;
  std::vector<int> route;  // vertex ids from start to goal (empty when not found)
  double cost = 0.0;
  int expanded = 0;        // vertices taken from the open list
  int edges_checked = 0;   // calls of edge_valid
};

// Candidate (unchecked) edges are checked lazily, with edge_valid(from, to), only when the vertex they lead
// to comes first in the open list through them (as in Lazy Weighted A*): most candidates of a dense roadmap
// are never checked. Invalid ones are skipped; without edge_valid every edge counts as valid.
// With use_heuristic false it is Dijkstra (h = 0), for graphs whose weights are not Euclidean lengths.
AStarResult aStar(const Roadmap& graph, int start, int goal, bool use_heuristic = true,
                  const std::function<bool(int, int)>& edge_valid = nullptr);

}  // namespace tb3_fsr

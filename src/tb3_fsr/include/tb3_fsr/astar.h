// A* on a roadmap (seed section 2.3): best-first on f = g + h with the Euclidean distance to the goal as h
// (admissible for length-weighted edges), re-parenting a vertex whenever a cheaper g reaches it.
#pragma once

#include <functional>
#include <vector>

#include "tb3_fsr/roadmap.h"

namespace tb3_fsr {

struct AStarResult {
  bool found = false;
  std::vector<int> route;  // vertex ids from start to goal (empty when not found)
  double cost = 0.0;
  int expanded = 0;        // vertices taken from the open list
};

// With use_heuristic false it is Dijkstra (h = 0), for graphs whose weights are not Euclidean lengths.
AStarResult aStar(const Roadmap& graph, int start, int goal, bool use_heuristic = true);

// Lazy A*: searches, checks the unchecked edges of the route found with edge_valid(a, b), drops the
// invalid ones and searches again until the route holds only valid edges.
AStarResult lazyAStar(Roadmap& graph, int start, int goal, const std::function<bool(int, int)>& edge_valid);

}  // namespace tb3_fsr

// The seed's Bidirectional RRT (section 2.2, parameters of section 4): two trees rooted at start and goal
// grown to tree_size nodes with straight edges of `step`, then the connection phase, alternating: one
// tree extends toward a random sample, the other extends greedily toward the new node with straight edges
// no longer than max_connect_edge. It stops after `connections` connections (1: the seed's single
// connection; more: its "multiple connection" improvement) or at the deadline.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "tb3_fsr/planning/deadline.h"
#include "tb3_fsr/planning/motion_check.h"
#include "tb3_fsr/planning/roadmap.h"

namespace tb3_fsr {

struct BiRRTParams {
  int tree_size = 50;
  double step = 0.8;              // m
  double max_connect_edge = 0.8;  // m
  int connections = 8;  // the multiple-connection default chosen with bench_planner
};

// Empty when valid, else what is wrong.
std::string validate(const BiRRTParams& params);

struct RRTTree {
  std::vector<Point2D> nodes;  // nodes[0] is the root
  std::vector<int> parent;     // -1 for the root
};

struct BiRRTResult {
  RRTTree start_tree;
  RRTTree goal_tree;
  // Connection edges as (start-tree node, goal-tree node).
  std::vector<std::pair<int, int>> connections;
  bool timed_out = false;
  size_t nodeCount() const { return start_tree.nodes.size() + goal_tree.nodes.size(); }
};

// Samples with the seeded mt19937_64 (the same seed gives the same trees). Throws std::invalid_argument for
// invalid parameters (validate).
BiRRTResult growBiRRT(const MotionCheck& check, const Point2D& start, const Point2D& goal,
                      const BiRRTParams& params, uint64_t seed, Deadline deadline);

// Both trees and all connection edges as one graph: vertex 0 is the start, vertex start_tree.size() the goal.
// With link_radius > 0 (beyond the seed) any two nodes of either tree closer than it are joined as well
// by candidate edges (checked only when A* would use them), so that A* can leave a tree's branch for a shorter
// way round an obstacle.
Roadmap buildRoadmap(const BiRRTResult& result, double link_radius);

}  // namespace tb3_fsr

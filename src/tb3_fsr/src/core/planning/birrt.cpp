#include "tb3_fsr/planning/birrt.h"

#include <limits>
#include <stdexcept>

#include "tb3_fsr/common/random.h"

namespace tb3_fsr {

namespace {

enum class ExtendStatus { kTrapped, kAdvanced, kReached };

// The same seed gives the same samples with any standard library (common/random.h).
class Sampler {
 public:
  Sampler(uint64_t seed, const Point2D& lo, const Point2D& hi) : rng_(seed), lo_(lo), hi_(hi) {}
  Point2D sample() { return {uniform(rng_, lo_.x, hi_.x), uniform(rng_, lo_.y, hi_.y)}; }

 private:
  std::mt19937_64 rng_;
  Point2D lo_, hi_;
};

int nearest(const RRTTree& tree, const Point2D& q) {
  int best = 0;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < tree.nodes.size(); ++i) {
    const double dx = tree.nodes[i].x - q.x, dy = tree.nodes[i].y - q.y;
    const double d2 = dx * dx + dy * dy;
    if (d2 < best_d2) best_d2 = d2, best = static_cast<int>(i);
  }
  return best;
}

int addNode(RRTTree& tree, const Point2D& p, int parent) {
  tree.nodes.push_back(p);
  tree.parent.push_back(parent);
  return static_cast<int>(tree.nodes.size()) - 1;
}

// The seed's Extend(T, q): one straight edge of at most `step` from q's nearest node toward q.
ExtendStatus extend(RRTTree& tree, const Point2D& q, double step, const MotionCheck& check, int* added) {
  const int near = nearest(tree, q);
  const Point2D from = tree.nodes[near];
  const double d = planarDistance(from, q);
  if (d < 1e-9) return ExtendStatus::kTrapped;  // q is already a node: nothing new
  const bool reaches = d <= step;
  const Point2D q_new = reaches ? q : Point2D{from.x + (q.x - from.x) * step / d, from.y + (q.y - from.y) * step / d};
  if (!check.isValid(from, q_new)) return ExtendStatus::kTrapped;
  *added = addNode(tree, q_new, near);
  return reaches ? ExtendStatus::kReached : ExtendStatus::kAdvanced;
}

// Greedy connection of `tree` toward `target` (a node of the other tree): straight edges of at most
// max_edge until the target is in reach (returns the node joined to it) or an obstacle stops it (-1).
int connect(RRTTree& tree, const Point2D& target, double max_edge, const MotionCheck& check, Deadline deadline) {
  int from = nearest(tree, target);
  while (true) {
    const Point2D p = tree.nodes[from];
    const double d = planarDistance(p, target);
    if (d <= max_edge) return check.isValid(p, target) ? from : -1;
    const Point2D q{p.x + (target.x - p.x) * max_edge / d, p.y + (target.y - p.y) * max_edge / d};
    if (!check.isValid(p, q) || expired(deadline)) return -1;
    from = addNode(tree, q, from);
  }
}

}  // namespace

std::string validate(const BiRRTParams& p) {
  if (p.tree_size < 1 || p.connections < 1) return "tree_size and connections must be >= 1";
  if (!(p.step > 0.0) || !(p.max_connect_edge > 0.0)) return "step and max_connect_edge must be > 0";
  return {};
}

BiRRTResult growBiRRT(const MotionCheck& check, const Point2D& start, const Point2D& goal,
                      const BiRRTParams& params, uint64_t seed, Deadline deadline) {
  if (const std::string why = validate(params); !why.empty()) throw std::invalid_argument("birrt: " + why);
  const Costmap& costmap = check.costmap();
  Sampler sampler(seed, costmap.freeMin(), costmap.freeMax());
  BiRRTResult r;
  addNode(r.start_tree, start, -1);
  addNode(r.goal_tree, goal, -1);
  // The clock is read every 16th iteration: a read costs about as much as an extension.
  int iteration = 0;
  auto timeUp = [&] { return ++iteration % 16 == 0 && expired(deadline); };

  // Phase 1: both trees to tree_size nodes.
  int added = -1;
  for (RRTTree* tree : {&r.start_tree, &r.goal_tree}) {
    while (static_cast<int>(tree->nodes.size()) < params.tree_size) {
      if (timeUp()) {
        r.timed_out = true;
        return r;
      }
      extend(*tree, sampler.sample(), params.step, check, &added);
    }
  }

  // Phase 2: alternate which tree explores and which one connects greedily.
  bool start_explores = true;
  while (static_cast<int>(r.connections.size()) < params.connections) {
    if (timeUp()) {
      r.timed_out = true;
      break;
    }
    RRTTree& explorer = start_explores ? r.start_tree : r.goal_tree;
    RRTTree& connector = start_explores ? r.goal_tree : r.start_tree;
    if (extend(explorer, sampler.sample(), params.step, check, &added) != ExtendStatus::kTrapped) {
      const int joined = connect(connector, explorer.nodes[added], params.max_connect_edge, check, deadline);
      if (joined >= 0) r.connections.push_back(start_explores ? std::make_pair(added, joined) : std::make_pair(joined, added));
    }
    start_explores = !start_explores;
  }
  return r;
}

Roadmap buildRoadmap(const BiRRTResult& r, double link_radius) {
  Roadmap graph;
  graph.reserve(static_cast<int>(r.nodeCount()));
  for (const Point2D& p : r.start_tree.nodes) graph.addVertex(p);
  const int offset = graph.size();
  for (const Point2D& p : r.goal_tree.nodes) graph.addVertex(p);
  // Degrees first, so that each adjacency list is allocated once.
  std::vector<size_t> degree(graph.size(), 0);
  for (size_t i = 1; i < r.start_tree.nodes.size(); ++i) ++degree[i], ++degree[r.start_tree.parent[i]];
  for (size_t i = 1; i < r.goal_tree.nodes.size(); ++i) ++degree[offset + i], ++degree[offset + r.goal_tree.parent[i]];
  for (const auto& c : r.connections) ++degree[c.first], ++degree[offset + c.second];
  for (int v = 0; v < graph.size(); ++v) graph.reserveEdges(v, degree[v]);
  for (size_t i = 1; i < r.start_tree.nodes.size(); ++i) graph.addEdge(static_cast<int>(i), r.start_tree.parent[i]);
  for (size_t i = 1; i < r.goal_tree.nodes.size(); ++i) {
    graph.addEdge(offset + static_cast<int>(i), offset + r.goal_tree.parent[i]);
  }
  for (const auto& c : r.connections) graph.addEdge(c.first, offset + c.second);
  graph.link(link_radius);
  return graph;
}

}  // namespace tb3_fsr

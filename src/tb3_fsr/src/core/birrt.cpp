#include "tb3_fsr/birrt.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace tb3_fsr {

namespace {

enum class ExtendStatus { kTrapped, kAdvanced, kReached };

// mt19937_64's output sequence is fixed by the standard; the conversion to [0, 1) is done here so that
// the same seed gives the same samples with any standard library.
class Sampler {
 public:
  Sampler(uint64_t seed, const Point2D& lo, const Point2D& hi) : rng_(seed), lo_(lo), hi_(hi) {}
  Point2D sample() { return {lo_.x + unit() * (hi_.x - lo_.x), lo_.y + unit() * (hi_.y - lo_.y)}; }

 private:
  double unit() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }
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
  const double d = distance(from, q);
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
    const double d = distance(p, target);
    if (d <= max_edge) return check.isValid(p, target) ? from : -1;
    const Point2D q{p.x + (target.x - p.x) * max_edge / d, p.y + (target.y - p.y) * max_edge / d};
    if (!check.isValid(p, q) || std::chrono::steady_clock::now() > deadline) return -1;
    from = addNode(tree, q, from);
  }
}

}  // namespace

BiRRTResult growBiRRT(const MotionCheck& check, const Point2D& start, const Point2D& goal,
                      const BiRRTParams& params, Deadline deadline) {
  if (params.tree_size < 1 || !(params.step > 0.0) || !(params.max_connect_edge > 0.0) || params.connections < 1) {
    throw std::invalid_argument("birrt: tree_size, step, max_connect_edge and connections must be positive");
  }
  const Costmap& costmap = check.costmap();
  Sampler sampler(params.seed, costmap.freeMin(), costmap.freeMax());
  BiRRTResult r;
  addNode(r.start_tree, start, -1);
  addNode(r.goal_tree, goal, -1);
  // The clock is read every 16th iteration: a read costs about as much as an extension.
  int iteration = 0;
  auto expired = [&] { return ++iteration % 16 == 0 && std::chrono::steady_clock::now() > deadline; };

  // Phase 1: both trees to tree_size nodes.
  int added = -1;
  for (RRTTree* tree : {&r.start_tree, &r.goal_tree}) {
    while (static_cast<int>(tree->nodes.size()) < params.tree_size) {
      if (expired()) {
        r.timed_out = true;
        return r;
      }
      extend(*tree, sampler.sample(), params.step, check, &added);
    }
  }

  // Phase 2: alternate which tree explores and which one connects greedily.
  bool start_explores = true;
  while (static_cast<int>(r.connections.size()) < params.connections) {
    if (expired()) {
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

namespace {

struct Link {
  int a, b;
  bool checked;
};

// Joined by a tree edge or a connection edge (roadmap ids: the goal tree's nodes follow the start tree's).
bool joined(const BiRRTResult& r, int u, int v) {
  const int offset = static_cast<int>(r.start_tree.nodes.size());
  if (u > v) std::swap(u, v);
  if (v < offset) return r.start_tree.parent[u] == v || r.start_tree.parent[v] == u;
  if (u >= offset) return r.goal_tree.parent[u - offset] == v - offset || r.goal_tree.parent[v - offset] == u - offset;
  return std::find(r.connections.begin(), r.connections.end(), std::make_pair(u, v - offset)) != r.connections.end();
}

}  // namespace

Roadmap buildRoadmap(const BiRRTResult& r, double link_radius) {
  const int offset = static_cast<int>(r.start_tree.nodes.size());
  const int n = offset + static_cast<int>(r.goal_tree.nodes.size());
  std::vector<Point2D> points(r.start_tree.nodes);
  points.insert(points.end(), r.goal_tree.nodes.begin(), r.goal_tree.nodes.end());
  // Every edge is listed before the graph is built, so that each adjacency list is allocated once.
  std::vector<Link> links;
  links.reserve(static_cast<size_t>(n) * 8);
  for (int i = 1; i < offset; ++i) links.push_back({i, r.start_tree.parent[i], true});
  for (int i = offset + 1; i < n; ++i) links.push_back({i, offset + r.goal_tree.parent[i - offset], true});
  for (const auto& c : r.connections) links.push_back({c.first, offset + c.second, true});
  if (link_radius > 0.0) {
    // Sweep over the nodes sorted by x: only pairs closer than the radius in x are compared.
    std::vector<std::pair<double, int>> order(n);
    for (int v = 0; v < n; ++v) order[v] = {points[v].x, v};
    std::sort(order.begin(), order.end());
    const double radius2 = link_radius * link_radius;
    for (size_t i = 0; i < order.size(); ++i) {
      const Point2D& a = points[order[i].second];
      for (size_t j = i + 1; j < order.size() && order[j].first - a.x <= link_radius; ++j) {
        const int u = order[i].second, v = order[j].second;
        const double dx = points[v].x - a.x, dy = points[v].y - a.y;
        if (dx * dx + dy * dy > radius2 || joined(r, u, v)) continue;
        links.push_back({u, v, false});
      }
    }
  }
  std::vector<size_t> degree(n, 0);
  for (const Link& l : links) ++degree[l.a], ++degree[l.b];
  Roadmap graph;
  graph.reserve(n);
  for (int v = 0; v < n; ++v) graph.reserveEdges(graph.addVertex(points[v]), degree[v]);
  for (const Link& l : links) l.checked ? graph.addEdge(l.a, l.b) : graph.addCandidateEdge(l.a, l.b);
  return graph;
}

}  // namespace tb3_fsr

#include "tb3_fsr/planning/birrt.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tb3_fsr/common/random.h"

namespace tb3_fsr {

namespace {
// Rejections before an informed sample is taken from the box as it is (an ellipse that barely meets the box).
constexpr int kMaxRejections = 64;
}  // namespace

std::string validate(const BiRRTParams& p) {
  if (p.tree_size < 1 || p.connections < 1) return "tree_size and connections must be >= 1";
  if (!(p.step > 0.0) || !(p.max_connect_edge > 0.0)) return "step and max_connect_edge must be > 0";
  if (!(p.local_share >= 0.0 && p.local_share <= 1.0) || !(p.local_margin >= 0.0)) {
    return "local_share must be in [0, 1] and local_margin >= 0";
  }
  return {};
}

BiRRT::BiRRT(const MotionCheck& check, const Point2D& start, const Point2D& goal, const BiRRTParams& params, uint64_t seed)
    : check_(check), params_(params), start_(start), goal_(goal), rng_(seed) {
  if (const std::string why = validate(params); !why.empty()) throw std::invalid_argument("birrt: " + why);
  lo_ = check.costmap().freeMin();
  hi_ = check.costmap().freeMax();
  add(tree(true), start, -1);
  add(tree(false), goal, -1);
}

bool BiRRT::startExplores() {
  const bool start = params_.balance ? r_.start_tree.nodes.size() <= r_.goal_tree.nodes.size() : start_explores_;
  start_explores_ = !start_explores_;
  return start;
}

Point2D BiRRT::sample(bool start_tree) {
  Point2D lo = restricted_ ? sample_lo_ : lo_, hi = restricted_ ? sample_hi_ : hi_;
  // No draw at all for the share when it is 0: the seed's samples stay the seed's.
  if (params_.local_share > 0.0 && uniform01(rng_) < params_.local_share) {
    const Tree t = tree(start_tree);
    const double m = params_.local_margin;
    const Point2D local_lo{std::max(lo.x, t.lo.x - m), std::max(lo.y, t.lo.y - m)};
    const Point2D local_hi{std::min(hi.x, t.hi.x + m), std::min(hi.y, t.hi.y + m)};
    if (local_lo.x < local_hi.x && local_lo.y < local_hi.y) lo = local_lo, hi = local_hi;
  }
  Point2D p{uniform(rng_, lo.x, hi.x), uniform(rng_, lo.y, hi.y)};
  for (int k = 1; restricted_ && k < kMaxRejections && !insideEllipse(p); ++k) {
    p = {uniform(rng_, lo.x, hi.x), uniform(rng_, lo.y, hi.y)};
  }
  return p;
}

bool BiRRT::insideEllipse(const Point2D& p) const {
  const double dx = p.x - centre_.x, dy = p.y - centre_.y;
  const double u = (dx * axis_.x + dy * axis_.y) / half_major_, v = (dy * axis_.x - dx * axis_.y) / half_minor_;
  return u * u + v * v < 1.0;
}

bool BiRRT::restrictSamples(double cost) {
  const double focal = distance(start_, goal_);
  if (!(cost > focal * (1.0 + 1e-9))) return false;
  const double half_major = cost / 2, half_minor = std::sqrt(cost * cost - focal * focal) / 2;
  const Point2D centre{(start_.x + goal_.x) / 2, (start_.y + goal_.y) / 2};
  const Point2D axis = focal > 0.0 ? Point2D{(goal_.x - start_.x) / focal, (goal_.y - start_.y) / focal} : Point2D{1.0, 0.0};
  // The ellipse's bounding box, clipped to the free cells' box.
  const double ex = std::hypot(half_major * axis.x, half_minor * axis.y);
  const double ey = std::hypot(half_major * axis.y, half_minor * axis.x);
  const Point2D lo{std::max(lo_.x, centre.x - ex), std::max(lo_.y, centre.y - ey)};
  const Point2D hi{std::min(hi_.x, centre.x + ex), std::min(hi_.y, centre.y + ey)};
  if (!(lo.x < hi.x) || !(lo.y < hi.y)) return false;
  restricted_ = true;
  centre_ = centre, axis_ = axis, half_major_ = half_major, half_minor_ = half_minor;
  sample_lo_ = lo, sample_hi_ = hi;
  return true;
}

double BiRRT::samplingArea() const {
  if (!restricted_) return (hi_.x - lo_.x) * (hi_.y - lo_.y);
  return std::min(M_PI * half_major_ * half_minor_, (sample_hi_.x - sample_lo_.x) * (sample_hi_.y - sample_lo_.y));
}

int BiRRT::add(Tree t, const Point2D& p, int parent) {
  if (t.nodes.nodes.empty()) t.lo = t.hi = p;
  t.lo = {std::min(t.lo.x, p.x), std::min(t.lo.y, p.y)};
  t.hi = {std::max(t.hi.x, p.x), std::max(t.hi.y, p.y)};
  t.nodes.nodes.push_back(p);
  t.nodes.parent.push_back(parent);
  t.index.add(p);
  return static_cast<int>(t.nodes.nodes.size()) - 1;
}

// The seed's Extend(T, q): one straight edge of at most `step` from q's nearest node toward q.
BiRRT::Extend BiRRT::extend(Tree t, const Point2D& q, int* added) {
  const int near = t.index.nearest(q);
  const Point2D from = t.nodes.nodes[near];
  const double d = distance(from, q);
  if (d < 1e-9) return Extend::kTrapped;  // q is already a node: nothing new
  const double step = params_.step;
  const bool reaches = d <= step;
  const Point2D q_new = reaches ? q : Point2D{from.x + (q.x - from.x) * step / d, from.y + (q.y - from.y) * step / d};
  if (!check_.isValid(from, q_new)) return Extend::kTrapped;
  *added = add(t, q_new, near);
  return reaches ? Extend::kReached : Extend::kAdvanced;
}

// Greedy connection of `t` toward `target` (a node of the other tree): straight edges of at most
// max_connect_edge until the target is in reach (returns the node joined to it) or an obstacle stops it (-1).
int BiRRT::connectGreedily(Tree t, const Point2D& target, Deadline deadline) {
  const double max_edge = params_.max_connect_edge;
  int from = t.index.nearest(target);
  while (true) {
    const Point2D p = t.nodes.nodes[from];
    const double d = distance(p, target);
    if (d <= max_edge) return check_.isValid(p, target) ? from : -1;
    const Point2D q{p.x + (target.x - p.x) * max_edge / d, p.y + (target.y - p.y) * max_edge / d};
    if (!check_.isValid(p, q) || expired(deadline)) return -1;
    from = add(t, q, from);
  }
}

bool BiRRT::connect(int connections, Deadline deadline) {
  int added = -1;
  // Phase 1: both trees to tree_size nodes.
  for (bool start : {true, false}) {
    while (!grown_ && static_cast<int>(tree(start).nodes.nodes.size()) < params_.tree_size) {
      if (timeUp(deadline)) return !(r_.timed_out = true);
      extend(tree(start), sample(start), &added);
    }
  }
  grown_ = true;
  // Phase 2: one tree explores, the other connects greedily toward the new node.
  while (static_cast<int>(r_.connections.size()) < connections) {
    if (timeUp(deadline)) return !(r_.timed_out = true);
    const bool start_explores = startExplores();
    if (extend(tree(start_explores), sample(start_explores), &added) == Extend::kTrapped) continue;
    const int joined = connectGreedily(tree(!start_explores), tree(start_explores).nodes.nodes[added], deadline);
    if (joined >= 0) r_.connections.push_back(start_explores ? std::make_pair(added, joined) : std::make_pair(joined, added));
  }
  return true;
}

bool BiRRT::densify(long samples, Deadline deadline) {
  int added = -1;
  for (long k = 0; k < samples; ++k) {
    if (timeUp(deadline)) return !(r_.timed_out = true);
    const bool start_explores = startExplores();
    const Point2D q = sample(start_explores);
    // The trees meet through the roadmap's links: no greedy connection here.
    if (extend(tree(start_explores), q, &added) == Extend::kTrapped && check_.costmap().isFree(q)) r_.free_samples.push_back(q);
  }
  return true;
}

BiRRTResult growBiRRT(const MotionCheck& check, const Point2D& start, const Point2D& goal,
                      const BiRRTParams& params, uint64_t seed, Deadline deadline) {
  BiRRT trees(check, start, goal, params, seed);
  trees.connect(params.connections, deadline);
  return trees.result();
}

Roadmap buildRoadmap(const BiRRTResult& r, double link_radius, int link_neighbours) {
  Roadmap graph;
  graph.reserve(static_cast<int>(r.nodeCount()));
  for (const Point2D& p : r.start_tree.nodes) graph.addVertex(p);
  const int offset = graph.size();
  for (const Point2D& p : r.goal_tree.nodes) graph.addVertex(p);
  for (const Point2D& p : r.free_samples) graph.addVertex(p);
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
  graph.link(link_radius, link_neighbours);
  return graph;
}

}  // namespace tb3_fsr

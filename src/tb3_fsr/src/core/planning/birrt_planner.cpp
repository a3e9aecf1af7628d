#include "tb3_fsr/planning/birrt_planner.h"


#include <cmath>

#include "tb3_fsr/common/path.h"
#include "tb3_fsr/planning/astar.h"
#include "tb3_fsr/planning/shortcut.h"

namespace tb3_fsr {

namespace {

std::vector<Segment> treeSegments(const RRTTree& tree) {
  std::vector<Segment> out;
  for (size_t i = 1; i < tree.nodes.size(); ++i) out.emplace_back(tree.nodes[tree.parent[i]], tree.nodes[i]);
  return out;
}

struct Candidate {
  std::vector<Point2D> route;  // the A* route on the roadmap
  std::vector<Point2D> path;   // after shortcutting
  double length = 0.0;
};

// A* on the roadmap of the trees, then the shortcut.
Candidate bestPath(const BiRRTResult& trees, const MotionCheck& check, const BiRRTPipelineParams& p) {
  const Roadmap graph = buildRoadmap(trees, p.roadmap_link_radius, p.roadmap_link_neighbours);
  const int goal_id = static_cast<int>(trees.start_tree.nodes.size());
  const AStarResult search = aStar(graph, 0, goal_id, true, [&](int a, int b) {
    return check.isValid(graph.vertex(a), graph.vertex(b));
  });
  Candidate c;
  for (int v : search.route) c.route.push_back(graph.vertex(v));
  c.path = p.shortcut ? shortcutPath(c.route, check, p.shortcut_spacing) : c.route;
  c.length = pathLength(c.path);
  return c;
}

}  // namespace

std::string validate(const BiRRTPipelineParams& p) {
  if (!(p.shortcut_spacing >= 0.0) || !(p.roadmap_link_radius >= 0.0)) {
    return "shortcut_spacing and roadmap_link_radius must be >= 0";
  }
  if (p.roadmap_link_neighbours < 0) return "roadmap_link_neighbours must be >= 0";
  if (p.improve_rounds < 0 || !(p.improve_tolerance >= 0.0) || !(p.improve_density >= 0.0) ||
      p.improve_dense_samples < 0) {
    return "improve_rounds, improve_tolerance, improve_density and improve_dense_samples must be >= 0";
  }
  return validate(p.trees);
}

long BiRRTPipelineParams::improveSamples(double area) const {
  const long dense = static_cast<long>(std::ceil(improve_density * area));
  if (improve_dense_samples <= 0 || dense <= improve_dense_samples) return dense;
  return improve_dense_samples + (dense - improve_dense_samples) / 2;
}

PlanResult BiRRTPlanner::solve(const MotionCheck& check, const Point2D& start, const Point2D& goal,
                               Deadline deadline) {
  const BiRRTPipelineParams& p = pipeline_;
  BiRRT trees(check, start, goal, p.trees, params().seed);
  trees.connect(p.trees.connections, deadline);
  PlanResult r;
  Candidate best;
  if (!trees.result().connections.empty()) {
    best = bestPath(trees.result(), check, p);
    r.debug.lengths.push_back(best.length);
    // Improvement rounds, each as dense in the (shrinking) ellipse (beyond improve_dense_samples at half the
    // density); they end when one gains too little or no path can be shorter. The deadline only cuts a round
    // short; the best path so far is kept.
    for (int round = 0; round < p.improve_rounds && trees.restrictSamples(best.length); ++round) {
      if (!trees.densify(p.improveSamples(trees.samplingArea()), deadline)) break;
      Candidate next = bestPath(trees.result(), check, p);
      const double gain = best.length - next.length;
      if (gain > 0.0) best = std::move(next);
      r.debug.lengths.push_back(best.length);
      if (gain < p.improve_tolerance * best.length) break;
    }
  }
  const BiRRTResult& grown = trees.result();
  r.nodes = grown.nodeCount();
  if (params().debug) {
    r.debug.start_tree = treeSegments(grown.start_tree);
    r.debug.goal_tree = treeSegments(grown.goal_tree);
    for (const auto& c : grown.connections) {
      r.debug.connections.emplace_back(grown.start_tree.nodes[c.first], grown.goal_tree.nodes[c.second]);
    }
  }
  if (grown.connections.empty()) {
    r.status = PlanStatus::kTimeout;
    r.message = "the trees did not connect within the time budget";
    return r;
  }
  r.path = std::move(best.path);
  if (params().debug) r.debug.route = std::move(best.route);
  r.status = PlanStatus::kOk;
  return r;
}

}  // namespace tb3_fsr

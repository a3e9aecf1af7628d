#include "tb3_fsr/planning/birrt_planner.h"

#include "tb3_fsr/planning/astar.h"
#include "tb3_fsr/planning/shortcut.h"

namespace tb3_fsr {

namespace {

std::vector<Segment> treeSegments(const RRTTree& tree) {
  std::vector<Segment> out;
  for (size_t i = 1; i < tree.nodes.size(); ++i) out.emplace_back(tree.nodes[tree.parent[i]], tree.nodes[i]);
  return out;
}

}  // namespace

std::string validate(const BiRRTPipelineParams& p) {
  if (!(p.shortcut_spacing >= 0.0) || !(p.roadmap_link_radius >= 0.0)) {
    return "shortcut_spacing and roadmap_link_radius must be >= 0";
  }
  return validate(p.trees);
}

PlanResult BiRRTPlanner::solve(const MotionCheck& check, const Point2D& start, const Point2D& goal,
                               Deadline deadline) {
  const BiRRTResult trees = growBiRRT(check, start, goal, pipeline_.trees, params().seed, deadline);
  PlanResult r;
  r.nodes = trees.nodeCount();
  if (params().debug) {
    r.debug.start_tree = treeSegments(trees.start_tree);
    r.debug.goal_tree = treeSegments(trees.goal_tree);
    for (const auto& c : trees.connections) {
      r.debug.connections.emplace_back(trees.start_tree.nodes[c.first], trees.goal_tree.nodes[c.second]);
    }
  }
  if (trees.connections.empty()) {
    r.status = PlanStatus::kTimeout;
    r.message = "the trees did not connect within the time budget";
    return r;
  }
  const Roadmap graph = buildRoadmap(trees, pipeline_.roadmap_link_radius);
  const int goal_id = static_cast<int>(trees.start_tree.nodes.size());
  const AStarResult search = aStar(graph, 0, goal_id, true, [&](int a, int b) {
    return check.isValid(graph.vertex(a), graph.vertex(b));
  });
  std::vector<Point2D> route;
  for (int v : search.route) route.push_back(graph.vertex(v));
  r.path = pipeline_.shortcut ? shortcutPath(route, check, pipeline_.shortcut_spacing) : route;
  if (params().debug) r.debug.route = std::move(route);
  r.status = PlanStatus::kOk;
  return r;
}

}  // namespace tb3_fsr

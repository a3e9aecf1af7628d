#include "bench_routes.h"

#include <cmath>
#include <fstream>
#include <random>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "tb3_fsr/common/path.h"
#include "tb3_fsr/common/random.h"
#include "tb3_fsr/planning/birrt_planner.h"

namespace tb3_fsr {

namespace {

constexpr double kDeg = M_PI / 180.0;

Route makeRoute(const std::string& name, const std::vector<Point2D>& v, double start_yaw, double goal_yaw) {
  return {name, planPoses(v, start_yaw, goal_yaw)};
}

}  // namespace

std::vector<Route> fixedRoutes() {
  return {
      makeRoute("aisle_straight", {{-3.0, -2.0}, {0.5, -2.0}}, 0.0, 0.0),
      makeRoute("corner_left", {{0.0, 0.0}, {2.0, 0.0}, {2.0, 1.5}}, 0.0, 90 * kDeg),
      makeRoute("zigzag", {{0.0, 0.0}, {1.5, 0.0}, {2.5, 1.2}, {4.0, 1.2}}, 0.0, 0.0),
      makeRoute("shelf_detour", {{0.0, 0.0}, {0.8, 0.6}, {2.5, 0.6}, {3.2, -0.4}, {4.5, -0.4}}, 90 * kDeg,
                -90 * kDeg),
      makeRoute("u_turn", {{0.0, 0.0}, {3.0, 0.0}, {3.0, 1.2}, {0.2, 1.2}}, 0.0, 180 * kDeg),
      makeRoute("cross_store", {{-4.0, -3.0}, {-2.0, -3.0}, {-1.0, -1.5}, {1.5, -1.5}, {2.0, 1.0}, {3.5, 2.5}},
                180 * kDeg, 45 * kDeg),
      makeRoute("short_hop", {{0.0, 0.0}, {0.4, 0.3}}, 0.0, -120 * kDeg),
  };
}

std::vector<Route> loadPlans(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file);
  std::vector<Route> out;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    const YAML::Node node = YAML::Load(line);  // JSON is YAML
    std::vector<Point2D> vertices;
    for (const YAML::Node& p : node["path"]) vertices.push_back({p[0].as<double>(), p[1].as<double>()});
    if (vertices.size() < 2) continue;
    out.push_back(makeRoute("plan_line_" + std::to_string(n), vertices, 0.0, 0.0));
  }
  return out;
}

std::vector<Route> plannedRoutes(const Costmap& costmap, const PlannerConfig& planner, const std::string& label, int n,
                                 unsigned seed) {
  std::mt19937_64 rng(seed);
  const Point2D lo = costmap.freeMin(), hi = costmap.freeMax();
  auto randomFree = [&] {
    for (;;) {
      const Point2D p{uniform(rng, lo.x, hi.x), uniform(rng, lo.y, hi.y)};
      if (costmap.isFree(p)) return p;
    }
  };
  std::vector<Route> out;
  for (int attempt = 0; static_cast<int>(out.size()) < n && attempt < 20 * n; ++attempt) {
    const Point2D start = randomFree(), goal = randomFree();
    const double start_yaw = uniform(rng, -M_PI, M_PI), goal_yaw = uniform(rng, -M_PI, M_PI);
    if (distance(start, goal) < 2.0 ||
        costmap.component(costmap.cellOf(start)) != costmap.component(costmap.cellOf(goal)))
      continue;
    PlannerParams common = planner.common;
    common.debug = false;
    common.seed = seed + attempt;
    const PlanResult r = BiRRTPlanner(common, planner.birrt).plan(costmap, start, goal);
    if (!r.ok()) continue;
    Route route = makeRoute(label + "_q" + std::to_string(out.size()), r.path, start_yaw, goal_yaw);
    route.costmap = &costmap;
    out.push_back(route);
  }
  return out;
}

}  // namespace tb3_fsr

// The routes bench_controllers drives: fixed store-like routes, seeded BiRRT routes on a map, or the `plan`
// CLI's output. Each is a plan as /plan carries it (planPoses).
#pragma once

#include <string>
#include <vector>

#include "tb3_fsr/common/pose.h"
#include "tb3_fsr/planning/costmap.h"

namespace tb3_fsr {

struct Route {
  std::string name;
  std::vector<Pose2D> plan;  // planPoses: pose 0 = start; intermediate yaws = arriving segment; last = goal yaw
  const Costmap* costmap = nullptr;  // the map it was planned on, for the clearance
};

// Routes like BiRRT + A* + shortcut ones on the bookstore (about 10 m x 10 m, aisles between shelves).
std::vector<Route> fixedRoutes();

// The `plan` CLI's output: one JSON object per line with "path": [[x, y], ...]; start and goal yaw 0.
// Throws std::runtime_error when the file cannot be read.
std::vector<Route> loadPlans(const std::string& file);

// n seeded queries between free cells at least 2 m apart (random start and goal yaws), planned with the seed's
// pipeline; the routes refer to `costmap`.
std::vector<Route> plannedRoutes(const Costmap& costmap, const std::string& label, int n, unsigned seed);

}  // namespace tb3_fsr

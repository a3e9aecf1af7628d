#include "tb3_fsr/planning/planner.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>

#include "tb3_fsr/common/path.h"

namespace tb3_fsr {

namespace {

std::string fmt(const char* what, const Point2D& p) {
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, "%s (%.3f, %.3f)", what, p.x, p.y);
  return buffer;
}

PlanResult failure(PlanStatus status, const std::string& message) {
  PlanResult r;
  r.status = status;
  r.message = message;
  return r;
}

}  // namespace

const char* statusName(PlanStatus status) {
  switch (status) {
    case PlanStatus::kOk: return "ok";
    case PlanStatus::kStartOccupied: return "start_occupied";
    case PlanStatus::kGoalOccupied: return "goal_occupied";
    case PlanStatus::kOutsideMap: return "outside_map";
    case PlanStatus::kInvalidRequest: return "invalid_request";
    case PlanStatus::kNoPath: return "no_path";
    case PlanStatus::kTimeout: return "timeout";
    case PlanStatus::kNoMap: return "no_map";
    case PlanStatus::kInvalidMap: return "invalid_map";
  }
  return "unknown";
}

std::string validate(const PlannerParams& p) {
  if (!(p.time_budget > 0.0)) return "time_budget must be > 0";
  return {};
}

PlanResult checkRequest(const Costmap& costmap, const Point2D& start, const Point2D& goal) {
  if (!std::isfinite(start.x) || !std::isfinite(start.y) || !std::isfinite(goal.x) || !std::isfinite(goal.y)) {
    return failure(PlanStatus::kInvalidRequest, "start and goal coordinates must be finite numbers");
  }
  if (costmap.empty()) return failure(PlanStatus::kNoMap, "no map received yet");
  if (!costmap.contains(start)) return failure(PlanStatus::kOutsideMap, fmt("start outside the map at", start));
  if (!costmap.contains(goal)) return failure(PlanStatus::kOutsideMap, fmt("goal outside the map at", goal));
  if (!costmap.isFree(start) && !costmap.isFootprintFree(start)) {
    return failure(PlanStatus::kStartOccupied, fmt("robot footprint in collision at start", start));
  }
  if (!costmap.isFree(goal)) {
    const char* why = costmap.isUnknown(goal) ? "goal in unknown space at" : "goal in an obstacle or its inflation at";
    return failure(PlanStatus::kGoalOccupied, fmt(why, goal));
  }
  const std::vector<int> reachable = costmap.startComponents(start);
  if (std::find(reachable.begin(), reachable.end(), costmap.component(costmap.cellOf(goal))) == reachable.end()) {
    return failure(PlanStatus::kNoPath, "the goal's free region is not connected to the start's");
  }
  PlanResult ok;
  ok.status = PlanStatus::kOk;
  return ok;
}

PlanResult Planner::plan(const Costmap& costmap, const Point2D& start, const Point2D& goal) {
  const auto begin = std::chrono::steady_clock::now();
  PlanResult r = checkRequest(costmap, start, goal);
  if (r.ok()) {
    try {
      r = solve(MotionCheck(costmap, start), start, goal, deadlineAfter(begin, params_.time_budget));
    } catch (const std::exception& e) {
      r = failure(PlanStatus::kInvalidRequest, std::string("planner parameters rejected: ") + e.what());
    }
    if (r.ok()) r.length = pathLength(r.path);
  }
  r.time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count();
  return r;
}

}  // namespace tb3_fsr

// The planner facade: one interface for the seed's BiRRT pipeline and the OMPL planners, typed errors
// with the codes of tb3_fsr/PlannerStatus.msg, the parameters every planner shares and the request checks.
// Each planner's own parameters live with it (birrt_planner.h, ompl_planner.h).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "tb3_fsr/planning/costmap.h"
#include "tb3_fsr/planning/deadline.h"
#include "tb3_fsr/planning/motion_check.h"

namespace tb3_fsr {

// Values equal tb3_fsr/PlannerStatus codes.
enum class PlanStatus : uint8_t {
  kOk = 0,
  kStartOccupied = 1,
  kGoalOccupied = 2,   // also a goal in unknown space unless allow_unknown
  kOutsideMap = 3,
  kInvalidRequest = 4,  // NaN or infinite coordinates, a quaternion that is no rotation
  kNoPath = 5,          // start and goal lie in different free components
  kTimeout = 6,         // no path within the time budget
  kNoMap = 7,
  kInvalidMap = 8,      // a map that cannot be used (the last good one stays)
};

// "ok", "start_occupied", ... (the CLI's status strings).
const char* statusName(PlanStatus status);

// What every planner takes.
struct PlannerParams {
  double time_budget = 1.0;  // s, per request
  uint64_t seed = 1;         // random numbers: the same seed gives the same path
  // Fill PlanDebug (for RViz; PRM* gives only its route). Off in the benchmark: copying an OMPL tree out
  // costs time; OMPL's node count is then only known for PRM* (its milestones).
  bool debug = true;
};

// Empty when the parameters are usable, else what is wrong with them.
std::string validate(const PlannerParams& params);

using Segment = std::pair<Point2D, Point2D>;

// What a planner built, for RViz.
struct PlanDebug {
  std::vector<Segment> start_tree;
  std::vector<Segment> goal_tree;
  std::vector<Segment> connections;
  std::vector<Point2D> route;  // before shortcutting / simplification
};

struct PlanResult {
  PlanStatus status = PlanStatus::kNoMap;
  std::string message;
  std::vector<Point2D> path;  // sparse vertices, path.front() == start and path.back() == goal exactly
  double length = 0.0;        // m
  double time_ms = 0.0;
  size_t nodes = 0;           // vertices of all trees / roadmaps
  PlanDebug debug;
  bool ok() const { return status == PlanStatus::kOk; }
};

class Planner {
 public:
  explicit Planner(const PlannerParams& params) : params_(params) {}
  virtual ~Planner() = default;
  const PlannerParams& params() const { return params_; }

  // Checks the request (typed errors), then plans within the time budget. Never throws for bad input.
  PlanResult plan(const Costmap& costmap, const Point2D& start, const Point2D& goal);

 protected:
  // Called with a valid request; fills status, message, path, nodes and debug.
  virtual PlanResult solve(const MotionCheck& check, const Point2D& start, const Point2D& goal,
                           Deadline deadline) = 0;

 private:
  PlannerParams params_;
};

// The request checks alone: kOk with an empty message when the planners may run.
PlanResult checkRequest(const Costmap& costmap, const Point2D& start, const Point2D& goal);

}  // namespace tb3_fsr

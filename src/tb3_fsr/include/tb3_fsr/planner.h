// The planner facade: one interface for the seed's BiRRT pipeline and the OMPL planners, typed errors
// with the codes of tb3_fsr/PlannerStatus.msg, and the request checks every planner shares.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "tb3_fsr/birrt.h"
#include "tb3_fsr/costmap.h"
#include "tb3_fsr/motion_check.h"

namespace tb3_fsr {

// Values equal tb3_fsr/PlannerStatus codes.
enum class PlanStatus : uint8_t {
  kOk = 0,
  kStartOccupied = 1,
  kGoalOccupied = 2,   // also a goal in unknown space unless allow_unknown
  kOutsideMap = 3,
  kInvalidRequest = 4,  // NaN or infinite coordinates
  kNoPath = 5,          // start and goal lie in different free components
  kTimeout = 6,         // no path within the time budget
  kNoMap = 7,
};

// "ok", "start_occupied", ... (the CLI's status strings).
const char* statusName(PlanStatus status);

struct PlannerParams {
  double time_budget = 1.0;     // s, per request
  bool shortcut = true;         // BiRRT: shortcut the A* route
  double shortcut_spacing = 0.1;  // m, resampling of the route before it is pulled tight
  double roadmap_link_radius = 1.6;  // m, BiRRT: also join tree nodes this close (0: the seed's roadmap)
  int roadmap_link_neighbours = 24;  // BiRRT: the radius shrinks where more nodes than this would lie within it (0: never)
  BiRRTParams birrt;            // its seed is the planners' seed
  // BiRRT, beyond the seed: after the first `connections` connections, improvement rounds. Each round draws
  // improve_density samples per m2 of the ellipse where a path shorter than the best can pass (informed
  // sampling, BiRRT::densify), then searches the roadmap again. They go on while a round shortens the best
  // path by at least improve_tolerance of its length, at most improve_rounds rounds (0: none, the seed's
  // pipeline): stopped by cost and count, deterministic for a seed; the time budget is only a safety cap.
  int improve_rounds = 8;
  double improve_tolerance = 0.03;
  double improve_density = 2.0;  // samples per m2
  double anytime_budget = 0.25;  // s, fixed planning time of the anytime OMPL planners (RRT*, PRM*)
  double ompl_range = 0.8;       // m, OMPL's tree step (RRTConnect, RRT*)
  // OMPL: the BiRRT's post-optimisation of the solution instead of OMPL's simplifySolution (bench_planner
  // compares the searches with the same post-optimisation).
  bool ompl_shortcut = false;
  // Fill PlanDebug (for RViz). Off in the benchmark: copying a dense OMPL roadmap out costs more than
  // planning; OMPL's node count is then only known for PRM* (its milestones).
  bool debug = true;

  // The BiRRT grown as the seed grows it: alternating trees, uniform samples, no improvement rounds, a fixed
  // link radius; it stops after birrt.connections connections.
  void useSeedGrowth() {
    birrt.balance = false;
    birrt.local_share = 0.0;
    improve_rounds = 0;
    roadmap_link_neighbours = 0;
  }
  // The seed's pipeline as the report ran it: its growth, one connection, the trees' own roadmap, no
  // shortcutting.
  static PlannerParams seedReport() {
    PlannerParams p;
    p.useSeedGrowth();
    p.birrt.connections = 1;
    p.roadmap_link_radius = 0.0;
    p.shortcut = false;
    return p;
  }
};

using Segment = std::pair<Point2D, Point2D>;

// What a planner built, for RViz.
struct PlanDebug {
  std::vector<Segment> start_tree;
  std::vector<Segment> goal_tree;
  std::vector<Segment> connections;
  std::vector<Point2D> route;  // before shortcutting / simplification
  // BiRRT: the best length after the first connections and after each improvement round (kept without debug).
  std::vector<double> lengths;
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
  virtual std::string name() const = 0;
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

// Empty when the parameters are usable, else what is wrong with them.
std::string invalidParams(const PlannerParams& params);

// The request checks alone: kOk with an empty message when the planners may run.
PlanResult checkRequest(const Costmap& costmap, const Point2D& start, const Point2D& goal);

}  // namespace tb3_fsr

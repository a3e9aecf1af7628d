// OMPL's RRTConnect, RRT* and PRM* behind the planner interface (beyond the seed, for comparison), each
// followed by OMPL's path simplifier within the same deadline. Lives in its own library (tb3_fsr_ompl): no
// OMPL type in this header.
#pragma once

#include <string>

#include "tb3_fsr/planning/planner.h"

namespace tb3_fsr {

struct OmplParams {
  double anytime_budget = 0.25;  // s, fixed planning time of the anytime planners (RRT*, PRM*)
  double range = 0.8;            // m, the tree step (RRTConnect, RRT*)
};

// Empty when valid, else what is wrong.
std::string validate(const OmplParams& params);

// How an OMPL planner spends its time: it searches until solve_end, the simplifier runs until end. The anytime
// planners (RRT*, PRM*) end anytime_budget after `now`, never beyond the request's deadline, and leave the last
// kFinishShare of that to what follows the search: the simplifier and freeing the planner (measured on the
// bookstore map after 225 ms of PRM*: simplification 0.5-2 ms, freeing its roadmap 15-30 ms). RRTConnect stops
// at its first solution and the simplifier has what is left of the request's deadline.
struct OmplSchedule {
  Deadline solve_end;
  Deadline end;
};
constexpr double kFinishShare = 0.2;
OmplSchedule omplSchedule(bool anytime, double anytime_budget, Deadline now, Deadline deadline);

class OmplPlanner : public Planner {
 public:
  enum class Kind { kRRTConnect, kRRTStar, kPRMStar };

  // OMPL seeds its random numbers once per process: the first OmplPlanner created sets the seed.
  OmplPlanner(Kind kind, const PlannerParams& common, const OmplParams& params);

 protected:
  PlanResult solve(const MotionCheck& check, const Point2D& start, const Point2D& goal, Deadline deadline) override;

 private:
  Kind kind_;
  OmplParams ompl_;
};

}  // namespace tb3_fsr

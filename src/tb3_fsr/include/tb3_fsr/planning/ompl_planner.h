// OMPL's RRTConnect, RRT* and PRM* behind the planner interface (beyond the seed, for comparison), each
// followed by OMPL's path simplifier. Lives in its own library (tb3_fsr_ompl): no OMPL type in this header.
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

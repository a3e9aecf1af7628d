// OMPL's RRTConnect, RRT* and PRM* behind the planner interface (beyond the seed, for comparison), each
// followed by OMPL's path simplifier. Lives in its own library (tb3_fsr_ompl): no OMPL type in this header.
#pragma once

#include "tb3_fsr/planning/planner.h"

namespace tb3_fsr {

class OmplPlanner : public Planner {
 public:
  enum class Kind { kRRTConnect, kRRTStar, kPRMStar };

  // OMPL seeds its random numbers once per process: the first OmplPlanner created sets the seed.
  OmplPlanner(Kind kind, const PlannerParams& params);
  std::string name() const override;

 protected:
  PlanResult solve(const MotionCheck& check, const Point2D& start, const Point2D& goal, Deadline deadline) override;

 private:
  Kind kind_;
};

}  // namespace tb3_fsr

// The seed's pipeline: BiRRT, A* on the roadmap of both trees and their connection edges, then
// (beyond the seed, switchable) collision-checked shortcutting.
#pragma once

#include "tb3_fsr/planning/planner.h"

namespace tb3_fsr {

class BiRRTPlanner : public Planner {
 public:
  explicit BiRRTPlanner(const PlannerParams& params) : Planner(params) {}
  std::string name() const override { return "birrt"; }

 protected:
  PlanResult solve(const MotionCheck& check, const Point2D& start, const Point2D& goal, Deadline deadline) override;
};

}  // namespace tb3_fsr

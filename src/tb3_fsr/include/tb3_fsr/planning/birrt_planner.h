// The seed's pipeline: BiRRT, A* on the roadmap of both trees and their connection edges, then
// (beyond the seed, switchable) collision-checked shortcutting.
#pragma once

#include <string>

#include "tb3_fsr/planning/birrt.h"
#include "tb3_fsr/planning/planner.h"

namespace tb3_fsr {

struct BiRRTPipelineParams {
  BiRRTParams trees;                 // grown with the planners' seed
  double roadmap_link_radius = 1.6;  // m, also join tree nodes this close (0: the seed's roadmap)
  bool shortcut = true;              // shortcut the A* route
  double shortcut_spacing = 0.1;     // m, resampling of the route before it is pulled tight
};

// Empty when valid, else what is wrong.
std::string validate(const BiRRTPipelineParams& params);

class BiRRTPlanner : public Planner {
 public:
  BiRRTPlanner(const PlannerParams& common, const BiRRTPipelineParams& params) : Planner(common), pipeline_(params) {}
  const BiRRTPipelineParams& pipeline() const { return pipeline_; }

 protected:
  PlanResult solve(const MotionCheck& check, const Point2D& start, const Point2D& goal, Deadline deadline) override;

 private:
  BiRRTPipelineParams pipeline_;
};

}  // namespace tb3_fsr

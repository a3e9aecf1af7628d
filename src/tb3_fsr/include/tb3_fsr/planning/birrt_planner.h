// The seed's pipeline: BiRRT, A* on the roadmap of both trees and their connection edges, then
// (beyond the seed, switchable) collision-checked shortcutting, and improvement rounds: informed
// densification of the trees and a new search while the path still gets shorter.
#pragma once

#include <string>

#include "tb3_fsr/planning/birrt.h"
#include "tb3_fsr/planning/planner.h"

namespace tb3_fsr {

struct BiRRTPipelineParams {
  BiRRTParams trees;                 // grown with the planners' seed
  double roadmap_link_radius = 1.6;  // m, also join tree nodes this close (0: the seed's roadmap)
  int roadmap_link_neighbours = 24;  // the radius shrinks where more nodes than this would lie within it (0: never)
  bool shortcut = true;              // shortcut the A* route
  double shortcut_spacing = 0.1;     // m, resampling of the route before it is pulled tight
  // After the first trees.connections connections, improvement rounds. Each draws improve_density samples per
  // m2 of the ellipse where a path shorter than the best can pass (informed sampling, BiRRT::densify), then
  // searches the roadmap again. They go on while a round shortens the best path by at least improve_tolerance
  // of its length, at most improve_rounds rounds (0: none, the seed's pipeline): stopped by cost and count,
  // deterministic for a seed; the time budget is only a safety cap.
  int improve_rounds = 8;
  double improve_tolerance = 0.03;
  double improve_density = 2.0;  // samples per m2
  // A round's samples beyond this many come at half the density (0: never). A first solution on a large map
  // can leave an ellipse of thousands of m2, which the full density makes the slowest rounds (bench_planner
  // office_80m: median 5.1 ms, p90 20.6 ms; with this, 3.7 ms and 12 ms). The bookstore maps' rounds stay
  // below it: their free cells' boxes are at most 19 x 19 m, 722 samples.
  long improve_dense_samples = 1000;
  // Samples of a round whose sampling area is `area` m2.
  long improveSamples(double area) const;

  // The pipeline grown as the seed grows it: the seed's trees (BiRRTParams::useSeedGrowth), no improvement
  // rounds, a fixed link radius; it stops after trees.connections connections.
  void useSeedGrowth() {
    trees.useSeedGrowth();
    improve_rounds = 0;
    roadmap_link_neighbours = 0;
  }
  // The seed's pipeline as the report ran it: its growth, one connection, the trees' own roadmap, no
  // shortcutting.
  static BiRRTPipelineParams seedReport() {
    BiRRTPipelineParams p;
    p.useSeedGrowth();
    p.trees.connections = 1;
    p.roadmap_link_radius = 0.0;
    p.shortcut = false;
    return p;
  }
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

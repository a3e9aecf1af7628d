// The benchmark's near-optimal reference: A* over the costmap's free cells with 16 neighbours (the 8
// adjacent cells and the 8 knight moves, each move segment-checked), then line-of-sight string pulling.
#pragma once

#include <vector>

#include "tb3_fsr/planning/motion_check.h"

namespace tb3_fsr {

struct GridSearchResult {
  bool found = false;
  std::vector<Point2D> grid_path;  // start, cell centres, goal
  std::vector<Point2D> path;       // after string pulling
  double length = 0.0;             // of `path`
  size_t expanded = 0;
};

GridSearchResult searchGrid16(const MotionCheck& check, const Point2D& start, const Point2D& goal);

}  // namespace tb3_fsr

// Is the rest of the plan still free? The navigator's check of the remaining path against the combined costmap
// (static map and obstacle layer, as /costmap and /costmap_updates carry it) each control period.
#pragma once

#include <vector>

#include "tb3_fsr/common/occupancy_grid.h"
#include "tb3_fsr/common/pose.h"

namespace tb3_fsr {

struct Blockage {
  bool blocked = false;
  double distance = 0.0;  // m along the remaining path from the robot to the first blocked point
  Point2D at;             // the first blocked point
};

struct BlockageCheck {
  double look_ahead = 2.0;    // m of the remaining path checked
  double escape = 0.4;        // m: inflated cells this close to the robot pass (a plan may start in the inflation)
  bool unknown_blocks = true; // unknown cells block (the planner's allow_unknown false)
};

// The first point of `route` (the plan's vertices), from its point nearest the robot, within look_ahead that
// lies in a cell the costmap blocks: lethal (Costmap::kLethalValue), inflated (kInflatedValue; not within
// `escape` of the robot before the path first reaches a free cell) or unknown. Sampled every half cell, and
// at the route's end.
Blockage findBlockage(const OccupancyGrid& costmap, const Point2D& robot, const std::vector<Point2D>& route,
                      const BlockageCheck& check);

}  // namespace tb3_fsr

// A seeded random map for the benchmark: a walled square with axis-aligned boxes and discs scattered in it.
#pragma once

#include <cstdint>

#include "tb3_fsr/common/occupancy_grid.h"

namespace tb3_fsr {

struct RandomObstacleMapParams {
  double size = 100.0;       // m, side of the square
  double resolution = 0.05;  // m per cell
  int obstacles = 700;       // half boxes, half discs
  double min_extent = 0.3;   // m, box side / disc diameter range
  double max_extent = 3.0;
  uint64_t seed = 7;
};

// Free (0) everywhere except the one-cell outer wall and the obstacles (100); origin at (-size/2, -size/2).
OccupancyGrid randomObstacleMap(const RandomObstacleMapParams& params);

}  // namespace tb3_fsr

#include "tb3_fsr/common/occupancy_grid.h"

#include <cmath>

namespace tb3_fsr {

OccupancyGrid::OccupancyGrid(int w, int h, double res, const Pose2D& o, int8_t fill)
    : width(w), height(h), resolution(res), origin(o), data(static_cast<size_t>(w) * h, fill) {}

Cell OccupancyGrid::worldToCell(double x, double y) const {
  return {static_cast<int>(std::floor((x - origin.x) / resolution)),
          static_cast<int>(std::floor((y - origin.y) / resolution))};
}

Point2D OccupancyGrid::cellToWorld(const Cell& c) const {
  return {origin.x + (c.x + 0.5) * resolution, origin.y + (c.y + 0.5) * resolution};
}

}  // namespace tb3_fsr

// A map_server image used as the world, like stage's floorplan: occupied and unknown cells are obstacles,
// and so is everything outside the grid.
#pragma once

#include <cstdint>
#include <vector>

#include "tb3_fsr/common/occupancy_grid.h"
#include "tb3_sim2d/world.h"

namespace tb3_sim2d {

class BitmapWorld : public World {
 public:
  // Cells with value -1 (unknown) or >= occupied_threshold are obstacles. Throws std::invalid_argument for
  // an empty grid or a rotated origin.
  explicit BitmapWorld(const tb3_fsr::OccupancyGrid& grid, int occupied_threshold = 50);

  const tb3_fsr::OccupancyGrid& grid() const { return grid_; }
  bool isObstacle(int cx, int cy) const {
    return cx < 0 || cy < 0 || cx >= grid_.width || cy >= grid_.height ||
           obstacle_[static_cast<std::size_t>(cy) * grid_.width + cx] != 0;
  }

  // Exact traversal of the cells the ray crosses (Amanatides-Woo); the distance is where the ray enters
  // the first obstacle cell.
  double castRay(const Point2D& origin, double angle, double max_range) const override;
  bool discCollides(const Point2D& centre, double radius) const override;
  // The grid's extent.
  Bounds bounds() const override;

 private:
  tb3_fsr::OccupancyGrid grid_;
  std::vector<uint8_t> obstacle_;
};

}  // namespace tb3_sim2d

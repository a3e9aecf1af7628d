#include "tb3_fsr/common/occupancy_grid.h"

#include <cmath>
#include <sstream>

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

std::string cellCountError(uint64_t width, uint64_t height, std::size_t max_cells) {
  std::ostringstream why;
  if (width == 0 || height == 0) {
    why << "empty grid (" << width << " x " << height << " cells)";
  } else if (width > max_cells || height > max_cells || width * height > max_cells) {
    why << width << " x " << height << " cells exceed max_map_cells (" << max_cells << ")";
  }
  return why.str();
}

std::string gridError(const OccupancyGrid& grid, std::size_t max_cells) {
  if (grid.width < 0 || grid.height < 0) return "negative grid size";
  if (std::string why = cellCountError(grid.width, grid.height, max_cells); !why.empty()) return why;
  std::ostringstream why;
  why.precision(17);
  if (grid.data.size() != static_cast<std::size_t>(grid.width) * grid.height) {
    why << grid.data.size() << " data values for " << grid.width << " x " << grid.height << " cells";
  } else if (!(grid.resolution > 0.0) || !std::isfinite(grid.resolution)) {
    why << "resolution " << grid.resolution << " is not a finite number > 0";
  } else if (!isFinite(grid.origin)) {
    why << "origin (" << grid.origin.x << ", " << grid.origin.y << ", " << grid.origin.theta << ") is not finite";
  }
  return why.str();
}

}  // namespace tb3_fsr

// A ROS-free occupancy grid with nav_msgs/OccupancyGrid's conventions: row-major, cell (0, 0) at the
// lower-left corner `origin`, values 0 (free) .. 100 (occupied), -1 unknown.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "tb3_fsr/common/pose.h"

namespace tb3_fsr {

struct Cell {
  int x = 0;  // column
  int y = 0;  // row, 0 at the bottom
};

struct OccupancyGrid {
  static constexpr int8_t kFree = 0;
  static constexpr int8_t kOccupied = 100;
  static constexpr int8_t kUnknown = -1;

  int width = 0;
  int height = 0;
  double resolution = 0.05;  // m per cell
  Pose2D origin;             // pose of the lower-left corner of cell (0, 0); only yaw 0 is used for indexing
  std::vector<int8_t> data;  // width * height, index = y * width + x

  OccupancyGrid() = default;
  OccupancyGrid(int width, int height, double resolution, const Pose2D& origin, int8_t fill = kUnknown);

  bool empty() const { return width <= 0 || height <= 0; }
  bool contains(const Cell& c) const { return c.x >= 0 && c.y >= 0 && c.x < width && c.y < height; }
  int index(const Cell& c) const { return c.y * width + c.x; }
  int8_t at(const Cell& c) const { return data[index(c)]; }
  int8_t& at(const Cell& c) { return data[index(c)]; }

  // The cell containing a world point (may lie outside the grid).
  Cell worldToCell(double x, double y) const;
  // The centre of a cell in world coordinates.
  Point2D cellToWorld(const Cell& c) const;
  bool containsWorld(double x, double y) const { return contains(worldToCell(x, y)); }
};

// Empty when a width x height grid (both > 0) has at most max_cells cells, else why not. Takes 64-bit sizes so
// that a message's uint32 width and height are checked before they become ints.
std::string cellCountError(uint64_t width, uint64_t height, std::size_t max_cells);

// Empty when the grid is usable (cellCountError, width * height data values, resolution finite and > 0,
// origin finite), else what is wrong with it.
std::string gridError(const OccupancyGrid& grid, std::size_t max_cells);

}  // namespace tb3_fsr
